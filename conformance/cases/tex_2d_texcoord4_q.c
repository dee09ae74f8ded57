/* clause: GL 1.5 §3.8 glTexCoord4f with q ≠ 1: the texture lookup uses (s/q, t/q), q interpolated with perspective; /work/probes/texture-sampling/FINDINGS.md §1 */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT);
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    tx_upload_random_2d(8, 8, 3);
    tx_filter(GL_NEAREST, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glTexCoord4f(0.01f, 0.02f, 0, 1.0f); glVertex2f(3, 2);
    glTexCoord4f(2.5f, 0.03f, 0, 2.5f); glVertex2f(62, 4);
    glTexCoord4f(1.2f, 1.1f, 0, 0.6f); glVertex2f(58, 61);
    glTexCoord4f(0.02f, 3.1f, 0, 3.0f); glVertex2f(1, 57);
    glEnd();
    GLfloat c[4]; glGetFloatv(GL_CURRENT_TEXTURE_COORDS, c); case_print4f("current texcoord", c);
    return case_finish();
}
