/* clause: GL 1.4 §3.8.14 (ARB_shadow) a projected shadow lookup: glTexCoord4f with q ≠ 1 divides r by q too (TXP), LINEAR, GL_TEXTURE_COMPARE_FAIL_VALUE absent; /work/probes/texture-sampling/FINDINGS.md §7 (depth compare on the SoA path; 2D reference = r) */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    GLfloat d[64];
    for (int i = 0; i < 64; i++) d[i] = (float)((i * 37) % 64) / 63.0f;
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 8, 8, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d);
    glEnable(GL_TEXTURE_2D);
    glColor4f(0.9f, 0.7f, 0.5f, 0.8f);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE); tx_filter(GL_LINEAR, GL_LINEAR); glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE); glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL); glBegin(GL_QUADS); glTexCoord4f(0.01f, 0.02f, 0.1f, 1.0f); glVertex2f(1, 1); glTexCoord4f(2.0f, 0.03f, 0.9f, 2.0f); glVertex2f(63, 2); glTexCoord4f(1.5f, 1.4f, 0.2f, 1.5f); glVertex2f(62, 63); glTexCoord4f(0.02f, 0.6f, 0.5f, 0.6f); glVertex2f(2, 62); glEnd();
    tx_print_texparam_i("compare mode", GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE);
    tx_print_texparam_i("compare func", GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC);
    tx_print_texparam_i("depth texture mode", GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE);
    tx_err("end");
    return case_finish();
}
