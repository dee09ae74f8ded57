/* clause: GL 1.5 §3.8.8 GL_NEAREST magnification of a 2D RGBA8 texture with GL_REPLACE: texel floor(s·w), REPEAT beyond [0,1]; /work/probes/texture-sampling/FINDINGS.md §2 */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT);
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    tx_upload_random_2d(8, 8, 7);
    tx_filter(GL_NEAREST, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    tx_quad(2, 3, 61, 60, -0.137f, -0.071f, 1.213f, 1.117f);
    return case_finish();
}
