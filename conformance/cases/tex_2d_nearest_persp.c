/* clause: GL 1.5 §3.8.8 GL_NEAREST minification and magnification without mipmaps on a perspective floor: texcoords divided by q per fragment, REPEAT; /work/probes/texture-sampling/FINDINGS.md §1-§2 */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    tx_persp_setup();
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    tx_upload_random_2d(16, 16, 5);
    tx_filter(GL_NEAREST, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    tx_floor(6.0f);
    tx_tilted(1.0f);
    return case_finish();
}
