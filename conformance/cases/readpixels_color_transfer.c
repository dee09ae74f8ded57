/* clause: GL 2.1 §4.3.2 glReadPixels colour transfer: scale and bias (unfused), the RGBA maps at lroundeven(clamp(c)*(size-1)), clamping for unsigned normalized types, none for GL_FLOAT (values beyond [0,1] returned), luminance of transferred colours; docs/mesa-findings.md "Pixel path" §5 */
#include "pixel.h"
static unsigned char fb[16 * 4 * 4];
static void rd(const char *what, GLenum f, GLenum t) {
    float fl[16 * 4 * 4]; GLubyte ub[16 * 4 * 4]; GLshort sh[16 * 4 * 4];
    if (t == GL_FLOAT) {
        glReadPixels(0, 0, 16, 4, f, t, fl); px_err(what);
        for (int i = 0; i < 8; i++) printf(" %.9g", fl[i * 7]); printf("\n");
    } else if (t == GL_SHORT) {
        glReadPixels(0, 0, 16, 4, f, t, sh); px_err(what);
        for (int i = 0; i < 8; i++) printf(" %d", sh[i * 7]); printf("\n");
    } else {
        glReadPixels(0, 0, 16, 4, f, t, ub); px_err(what);
        for (int i = 0; i < 8; i++) printf(" %u", ub[i * 7]); printf("\n");
    }
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 4);
    px_fill(fb, sizeof fb);
    glWindowPos2i(0, 0); glDrawPixels(16, 4, GL_RGBA, GL_UNSIGNED_BYTE, fb);
    glPixelTransferf(GL_RED_SCALE, 2); glPixelTransferf(GL_GREEN_SCALE, -1); glPixelTransferf(GL_BLUE_SCALE, 0.3f);
    glPixelTransferf(GL_ALPHA_SCALE, 1.7f); glPixelTransferf(GL_RED_BIAS, -0.5f); glPixelTransferf(GL_GREEN_BIAS, 1);
    glPixelTransferf(GL_BLUE_BIAS, 0.1f); glPixelTransferf(GL_ALPHA_BIAS, -0.2f);
    rd("scale/bias RGBA FLOAT", GL_RGBA, GL_FLOAT); rd("scale/bias RGBA UNSIGNED_BYTE", GL_RGBA, GL_UNSIGNED_BYTE);
    rd("scale/bias RGBA SHORT", GL_RGBA, GL_SHORT); rd("scale/bias LUMINANCE FLOAT", GL_LUMINANCE, GL_FLOAT);
    rd("scale/bias LUMINANCE_ALPHA UNSIGNED_BYTE", GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE);
    GLfloat m3[3] = {0.9f, 0.1f, 0.5f}, m5[5] = {0, 0.25f, 1, 0.75f, 0.5f};
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, m3); glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 5, m5);
    glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 1, (GLfloat[]){0.33f}); glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 2, (GLfloat[]){1, 0});
    glPixelTransferi(GL_MAP_COLOR, 1);
    rd("scale/bias + maps RGBA FLOAT", GL_RGBA, GL_FLOAT); rd("scale/bias + maps RGBA UNSIGNED_BYTE", GL_RGBA, GL_UNSIGNED_BYTE);
    rd("scale/bias + maps BGRA FLOAT", GL_BGRA, GL_FLOAT);
    glPixelTransferf(GL_RED_SCALE, 1); glPixelTransferf(GL_GREEN_SCALE, 1); glPixelTransferf(GL_BLUE_SCALE, 1); glPixelTransferf(GL_ALPHA_SCALE, 1);
    glPixelTransferf(GL_RED_BIAS, 0); glPixelTransferf(GL_GREEN_BIAS, 0); glPixelTransferf(GL_BLUE_BIAS, 0); glPixelTransferf(GL_ALPHA_BIAS, 0);
    rd("maps only RGBA FLOAT", GL_RGBA, GL_FLOAT); rd("maps only RED UNSIGNED_BYTE", GL_RED, GL_UNSIGNED_BYTE);
    rd("maps only LUMINANCE FLOAT", GL_LUMINANCE, GL_FLOAT);
    glPixelTransferi(GL_MAP_COLOR, 0);
    glPixelTransferi(GL_INDEX_SHIFT, 2); glPixelTransferi(GL_INDEX_OFFSET, 3);
    rd("index shift/offset do not touch colours", GL_RGBA, GL_UNSIGNED_BYTE);
    return case_finish();
}
