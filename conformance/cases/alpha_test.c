/* clause: GL 2.1 §4.1.4 alpha test: glAlphaFunc with each comparison against a smooth alpha ramp */
#include "case.h"
int main(int argc, char **argv) {
    static const GLenum fn[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glEnable(GL_ALPHA_TEST);
    for (int i = 0; i < 8; i++) {
        glAlphaFunc(fn[i], 0.5f);
        glBegin(GL_TRIANGLE_STRIP);
        glColor4f(1, i / 7.0f, 0, 0); glVertex2f(0, 8.0f * i);
        glColor4f(0, i / 7.0f, 1, 1); glVertex2f(64, 8.0f * i);
        glColor4f(1, i / 7.0f, 0, 0); glVertex2f(0, 8.0f * i + 8);
        glColor4f(0, i / 7.0f, 1, 1); glVertex2f(64, 8.0f * i + 8);
        glEnd();
    }
    GLint f;
    GLfloat ref;
    glGetIntegerv(GL_ALPHA_TEST_FUNC, &f);
    glGetFloatv(GL_ALPHA_TEST_REF, &ref);
    printf("GL_ALPHA_TEST_FUNC 0x%04x GL_ALPHA_TEST_REF %g\n", f, ref);
    glAlphaFunc(GL_LESS, 1.5f);
    glGetFloatv(GL_ALPHA_TEST_REF, &ref);
    printf("ref clamped: %g\n", ref);
    return case_finish();
}
