/* clause: GL 1.5 §3.8.7 wrap mode GL_CLAMP_TO_BORDER on s and t with a border colour, NEAREST (left) and LINEAR (right), coordinates from -1.3 to 2.2; /work/probes/texture-sampling/FINDINGS.md §2 (AoS/SoA wraps) */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 48);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT);
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    tx_upload_random_2d(4, 4, 17);
    tx_wrap(GL_CLAMP_TO_BORDER, GL_CLAMP_TO_BORDER);
    GLfloat bc[4] = {0.9f, 0.1f, 0.6f, 0.8f};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bc);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    tx_filter(GL_NEAREST, GL_NEAREST);
    tx_quad(1, 1, 47, 47, -1.31f, -1.27f, 2.23f, 2.19f);
    tx_filter(GL_LINEAR, GL_LINEAR);
    tx_quad(49, 1, 95, 47, -1.31f, -1.27f, 2.23f, 2.19f);
    tx_print_texparam_i("wrap s", GL_TEXTURE_2D, GL_TEXTURE_WRAP_S);
    tx_print_texparam_i("wrap t", GL_TEXTURE_2D, GL_TEXTURE_WRAP_T);
    return case_finish();
}
