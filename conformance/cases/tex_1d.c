/* clause: GL 1.5 §3.8 1D textures: glTexImage1D, NEAREST and LINEAR, LINEAR_MIPMAP_LINEAR in perspective, REPEAT and CLAMP_TO_EDGE, t ignored; GL_TEXTURE_2D enabled wins over 1D (§3.8.15); /work/probes/texture-sampling/FINDINGS.md §6 */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GLuint t[2]; glGenTextures(2, t);
    glBindTexture(GL_TEXTURE_1D, t[0]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int l = 0, w = 16; w >= 1; l++, w /= 2) { GLubyte *p = tx_random_rgba(w, 1, 1, 121 + l); glTexImage1D(GL_TEXTURE_1D, l, GL_RGBA8, w, 0, GL_RGBA, GL_UNSIGNED_BYTE, p); free(p); }
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_1D);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST); glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    tx_quad(1, 1, 31, 15, -0.31f, 0.0f, 1.27f, 5.0f);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    tx_quad(33, 1, 63, 15, -0.31f, 0.0f, 1.27f, 5.0f);
    glBindTexture(GL_TEXTURE_2D, t[1]); tx_upload_random_2d(4, 4, 129); tx_filter(GL_NEAREST, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    tx_quad(1, 17, 63, 27, 0.01f, 0.02f, 1.01f, 1.02f);
    glDisable(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glViewport(0, 28, 64, 36); tx_persp_setup();
    tx_floor(3.0f);
    tx_print_level(GL_TEXTURE_1D, 2);
    return case_finish();
}
