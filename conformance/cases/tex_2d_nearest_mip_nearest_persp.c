/* clause: GL 1.5 §3.8.8 GL_NEAREST_MIPMAP_NEAREST on a perspective floor and a tilted quad: per-quad LOD from llvmpipe's derivatives and log2 approximation, level selection and blend; /work/probes/texture-sampling/FINDINGS.md §3-§4 */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    tx_persp_setup();
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    tx_upload_random_mips(32, 32, 21);
    tx_filter(GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    tx_floor(8.0f);
    tx_tilted(2.0f);
    return case_finish();
}
