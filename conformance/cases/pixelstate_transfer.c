/* clause: GL 2.1 §3.6.3 table 6.17 glPixelTransfer{i,f} and glPixelZoom state: every pname through all four getters, int/float conversions ((GLint) truncation for INDEX_SHIFT/OFFSET, != 0 for MAP_*), no range checks, bad pnames INVALID_ENUM, inside Begin/End; docs/mesa-findings.md "Pixel path" §4 */
#include "pixel.h"
static const GLenum PT[] = {GL_MAP_COLOR, GL_MAP_STENCIL, GL_INDEX_SHIFT, GL_INDEX_OFFSET, GL_RED_SCALE, GL_RED_BIAS, GL_GREEN_SCALE, GL_GREEN_BIAS,
                            GL_BLUE_SCALE, GL_BLUE_BIAS, GL_ALPHA_SCALE, GL_ALPHA_BIAS, GL_DEPTH_SCALE, GL_DEPTH_BIAS, GL_ZOOM_X, GL_ZOOM_Y};
static void show(GLenum p) {
    GLint i; GLboolean b; GLfloat f; GLdouble d;
    glGetIntegerv(p, &i); glGetBooleanv(p, &b); glGetFloatv(p, &f); glGetDoublev(p, &d);
    printf("0x%04x = %d / %d / %.9g / %.17g\n", p, i, b, f, d);
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    for (int i = 0; i < 16; i++) { printf("default "); show(PT[i]); }
    float vals[] = {2.7f, -3.9f, 1e10f, -0.5f, 0.49999f, 2.5f, 1.0f / 3};
    for (int k = 0; k < 7; k++) {
        for (int i = 0; i < 14; i++) glPixelTransferf(PT[i], vals[k]);
        glPixelZoom(vals[k], -vals[k]);
        printf("all set to %g (f):\n", vals[k]); for (int i = 0; i < 16; i++) { printf("  "); show(PT[i]); }
        px_err("  errors");
    }
    for (int i = 0; i < 14; i++) glPixelTransferi(PT[i], -7);
    printf("all set to -7 (i):\n"); for (int i = 0; i < 14; i++) { printf("  "); show(PT[i]); }
    glPixelTransferi(GL_ZOOM_X, 1); px_err("glPixelTransferi(GL_ZOOM_X)");
    glPixelTransferf(0x1234, 1); px_err("bogus pname");
    glPixelTransferi(GL_INDEX_SHIFT, 2147483647); glPixelTransferf(GL_INDEX_OFFSET, 3e9f); printf("big: "); show(GL_INDEX_SHIFT); show(GL_INDEX_OFFSET);
    glBegin(GL_POINTS); glPixelTransferf(GL_RED_SCALE, 5); glPixelZoom(3, 3); glEnd(); px_err("inside Begin/End"); show(GL_RED_SCALE);
    return case_finish();
}
