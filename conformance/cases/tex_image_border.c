/* clause: GL 1.5 §3.8.1/§3.8.7 a texture image with border = 1 (10×10 data for an 8×8 image): GL_TEXTURE_BORDER, the width/height reported, and CLAMP/LINEAR sampling at the edges as Mesa does it; /work/probes/texture-sampling/probe_misc.out */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    GLubyte *src = tx_random_rgba(10, 10, 1, 61);
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 10, 10, 1, GL_RGBA, GL_UNSIGNED_BYTE, src);
    tx_err("border 1");
    tx_print_level(GL_TEXTURE_2D, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 2, GL_RGBA, GL_UNSIGNED_BYTE, src);
    tx_err("border 2");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 10, 10, 1, GL_RGBA, GL_UNSIGNED_BYTE, src);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    tx_filter(GL_LINEAR, GL_LINEAR);
    tx_wrap(GL_CLAMP, GL_CLAMP);
    tx_quad(1, 1, 31, 31, -0.23f, -0.17f, 1.19f, 1.27f);
    free(src);
    return case_finish();
}
