/* clause: GL 2.1 §3.6.1, §4.3.2, table 6.16-6.17 glPixelStore{i,f} for all 16 pnames: defaults through all four getters, glPixelStoref rounding with lroundf, booleans as param != 0, negative values and bad alignments INVALID_VALUE (value kept), bad pname INVALID_ENUM, inside glBegin/glEnd INVALID_OPERATION; docs/mesa-findings.md "Pixel path" §6 */
#include "pixel.h"
static const GLenum PS[] = {GL_PACK_SWAP_BYTES, GL_PACK_LSB_FIRST, GL_PACK_ROW_LENGTH, GL_PACK_IMAGE_HEIGHT, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS, GL_PACK_SKIP_IMAGES, GL_PACK_ALIGNMENT,
                            GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST, GL_UNPACK_ROW_LENGTH, GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_SKIP_IMAGES, GL_UNPACK_ALIGNMENT};
static void show(GLenum p) {
    GLint i; GLboolean b; GLfloat f; GLdouble d;
    glGetIntegerv(p, &i); glGetBooleanv(p, &b); glGetFloatv(p, &f); glGetDoublev(p, &d);
    printf("0x%04x = %d / %d / %.9g / %.17g", p, i, b, f, d);
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    for (int i = 0; i < 16; i++) { printf("default "); show(PS[i]); printf("\n"); }
    float fv[] = {2.5f, 3.5f, 2.4999f, -0.4f, -0.5f, 0.49f, 1e9f, 3e9f, -3e9f, 1.5f, 7.5f, 8.4f, 0.4f, 0.5f, -7.0f, NAN};
    for (int i = 0; i < 16; i++) {
        for (int k = 0; k < 16; k++) glPixelStorei(PS[k], PS[k] == GL_PACK_ALIGNMENT || PS[k] == GL_UNPACK_ALIGNMENT ? 4 : 0);
        glPixelStoref(PS[i], fv[i]); GLenum e = glGetError();
        printf("glPixelStoref(0x%04x, %g): %s, ", PS[i], fv[i], px_err_name(e)); show(PS[i]); printf("\n");
    }
    int al[] = {0, 1, 2, 3, 4, 5, 8, 16, -1};
    for (int i = 0; i < 9; i++) {
        glPixelStorei(GL_UNPACK_ALIGNMENT, 2); glPixelStorei(GL_UNPACK_ALIGNMENT, al[i]); GLenum e = glGetError();
        printf("UNPACK_ALIGNMENT %d: %s, ", al[i], px_err_name(e)); show(GL_UNPACK_ALIGNMENT); printf("\n");
    }
    for (int i = 0; i < 16; i++) { glPixelStorei(PS[i], 6); glPixelStorei(PS[i], -1); GLenum e = glGetError(); printf("-1: %s, ", px_err_name(e)); show(PS[i]); printf("\n"); }
    glPixelStorei(GL_UNPACK_SWAP_BYTES, 7); printf("SWAP_BYTES 7: "); show(GL_UNPACK_SWAP_BYTES); printf("\n");
    glPixelStorei(GL_PACK_LSB_FIRST, -3); printf("LSB_FIRST -3: %s ", px_err_name(glGetError())); show(GL_PACK_LSB_FIRST); printf("\n");
    glPixelStorei(0x1234, 1); px_err("bogus pname");
    glPixelStoref(0x1234, -1); px_err("bogus pname, bad value (f)");
    glBegin(GL_POINTS); glPixelStorei(GL_UNPACK_ALIGNMENT, 1); glEnd(); px_err("inside Begin/End");
    glBegin(GL_POINTS); glPixelStorei(0x1234, 1); glEnd(); px_err("inside Begin/End, bogus pname");
    return case_finish();
}
