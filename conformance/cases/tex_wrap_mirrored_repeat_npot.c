/* clause: GL 1.5 §3.8.7 (ARB_texture_non_power_of_two) wrap mode GL_MIRRORED_REPEAT on a 5×3 texture, NEAREST (left) and LINEAR (right): NPOT texel addressing; /work/probes/texture-sampling/FINDINGS.md §2 */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 48);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT);
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    tx_upload_random_2d(5, 3, 23);
    tx_wrap(GL_MIRRORED_REPEAT, GL_MIRRORED_REPEAT);
    GLfloat bc[4] = {0.2f, 0.95f, 0.4f, 0.7f};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bc);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    tx_filter(GL_NEAREST, GL_NEAREST);
    tx_quad(1, 1, 47, 47, -1.13f, -0.91f, 2.07f, 2.11f);
    tx_filter(GL_LINEAR, GL_LINEAR);
    tx_quad(49, 1, 95, 47, -1.13f, -0.91f, 2.07f, 2.11f);
    return case_finish();
}
