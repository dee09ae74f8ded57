/* clause: GL 1.5 §3.8.15/§6.1 texture enables per unit: glIsEnabled of 1D/2D/3D/CUBE_MAP and TEXTURE_GEN_* on each unit, the target precedence cube > 3D > 2D > 1D when several are enabled (drawn), glEnable on a unit ≥ GL_MAX_TEXTURE_UNITS via glActiveTexture is an error; glGet of the bindings per unit */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 16);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    GLuint t[4]; glGenTextures(4, t);
    GLubyte *p = tx_random_rgba(4, 4, 4, 2101);
    glBindTexture(GL_TEXTURE_1D, t[0]); glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p); glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, t[1]); glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p + 16); tx_filter(GL_NEAREST, GL_NEAREST);
    glBindTexture(GL_TEXTURE_3D, t[2]); glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p); glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_CUBE_MAP, t[3]);
    for (int f = 0; f < 6; f++) glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA8, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, p + 40 * f);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    static const GLenum en[4] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP};
    for (int i = 0; i < 4; i++) {
        glEnable(en[i]);
        glBegin(GL_QUADS);
        glTexCoord3f(0.3f, 0.01f, 0.6f); glVertex2f(16 * i, 0); glTexCoord3f(0.9f, 0.02f, 0.7f); glVertex2f(16 * i + 16, 0);
        glTexCoord3f(0.8f, 0.97f, 0.5f); glVertex2f(16 * i + 16, 16); glTexCoord3f(0.2f, 0.98f, 0.8f); glVertex2f(16 * i, 16);
        glEnd();
    }
    for (int u = 0; u < 2; u++) {
        glActiveTexture(GL_TEXTURE0 + u);
        printf("unit %d:", u);
        for (int i = 0; i < 4; i++) printf(" 0x%x=%d", en[i], glIsEnabled(en[i]));
        for (int i = 0; i < 4; i++) printf(" gen%d=%d", i, glIsEnabled(GL_TEXTURE_GEN_S + i));
        GLint b; glGetIntegerv(GL_TEXTURE_BINDING_3D, &b); printf(" binding3D=%d", b);
        glGetIntegerv(GL_TEXTURE_BINDING_1D, &b); printf(" binding1D=%d\n", b);
    }
    glActiveTexture(GL_TEXTURE0 + 8); tx_err("ActiveTexture(8)");
    glActiveTexture(GL_TEXTURE7); glEnable(GL_TEXTURE_2D); tx_err("enable 2D on unit 7");
    GLboolean bv; glGetBooleanv(GL_TEXTURE_2D, &bv); printf("unit 7 2D via glGetBooleanv %d\n", bv);
    free(p);
    return case_finish();
}
