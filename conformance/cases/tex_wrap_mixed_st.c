/* clause: GL 1.5 §3.8.7 s and t wrap independently: MIRRORED_REPEAT×CLAMP_TO_BORDER, REPEAT×CLAMP, CLAMP_TO_EDGE×MIRRORED_REPEAT, LINEAR; /work/probes/texture-sampling/FINDINGS.md §2 */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 32);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT);
    static const GLenum m[3][2] = {{GL_MIRRORED_REPEAT, GL_CLAMP_TO_BORDER}, {GL_REPEAT, GL_CLAMP}, {GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT}};
    GLfloat bc[4] = {1.0f, 1.0f, 0.0f, 1.0f};
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    for (int i = 0; i < 3; i++) {
        GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
        tx_upload_random_2d(4, 8, 31 + i);
        tx_wrap(m[i][0], m[i][1]);
        glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bc);
        tx_filter(GL_LINEAR, GL_LINEAR);
        tx_quad(1 + 32 * i, 1, 31 + 32 * i, 31, -1.07f, -0.93f, 2.11f, 1.89f);
    }
    return case_finish();
}
