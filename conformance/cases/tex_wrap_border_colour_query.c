/* clause: GL 1.5 §3.8.4/§6.1.7 GL_TEXTURE_BORDER_COLOR: set by fv/iv, queried by fv/iv (as Mesa stores and clamps it), and used for CLAMP_TO_BORDER sampling of an out-of-range colour; /work/probes/texture-sampling/FINDINGS.md §2 */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT);
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    tx_upload_random_2d(2, 2, 41);
    GLfloat f[4];
    GLint iv[4];
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, f); case_print4f("default fv", f);
    GLfloat bc[4] = {1.5f, -0.25f, 0.5f, 0.3f};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bc);
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, f); case_print4f("after fv (1.5,-0.25,0.5,0.3)", f);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, iv); case_print4i("as iv", iv);
    GLint ib[4] = {2147483647, 0, 1073741824, -2147483647};
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, ib);
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, f); case_print4f("after iv", f);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bc);
    tx_wrap(GL_CLAMP_TO_BORDER, GL_CLAMP_TO_BORDER);
    tx_filter(GL_LINEAR, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    tx_quad(1, 1, 31, 31, -0.7f, -0.6f, 1.6f, 1.7f);
    tx_err("end");
    return case_finish();
}
