/* clause: GL 2.1 §3.4.2 wide lines: width rounded, x-major lines widen in y, y-major in x; mesa-behaviour.md §4.4 llvmpipe lines */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    for (int w = 1; w <= 4; w++) {
        glLineWidth((float)w);
        glBegin(GL_LINES);
        glColor3f(1, w / 4.0f, 0);
        glVertex2f(3.3f, 4.2f + 7 * (w - 1)); glVertex2f(30.6f, 7.7f + 7 * (w - 1));     /* x-major */
        glColor3f(0, w / 4.0f, 1);
        glVertex2f(36.2f + 7 * (w - 1), 3.4f); glVertex2f(39.1f + 7 * (w - 1), 29.6f);   /* y-major */
        glEnd();
    }
    glLineWidth(2.5f);
    GLfloat q;
    glGetFloatv(GL_LINE_WIDTH, &q);
    printf("GL_LINE_WIDTH %g\n", q);
    glBegin(GL_LINES);
    glColor3f(1, 1, 1);
    glVertex2f(4.1f, 40.3f); glVertex2f(58.3f, 58.2f);
    glEnd();
    return case_finish();
}
