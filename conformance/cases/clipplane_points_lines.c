/* clause: GL 2.1 §2.12 user clip planes on points (kept iff the centre is inside) and lines (clipped, colours interpolated), wide lines and large points included */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glClear(GL_COLOR_BUFFER_BIT);
    const GLdouble p[4] = {1, -0.5, 0, -10.3};
    glClipPlane(GL_CLIP_PLANE2, p);
    glEnable(GL_CLIP_PLANE2);
    glPointSize(5);
    glBegin(GL_POINTS);
    for (int i = 0; i < 8; i++) {
        glColor3f(1, 0.1f * i, 0);
        glVertex2f(8.5f + 3.1f * i, 4.5f + 1.7f * i);
    }
    glEnd();
    glPointSize(1);
    glBegin(GL_LINES);
    for (int i = 0; i < 8; i++) {
        glColor3f(0, 1, 0); glVertex2f(1.3f, 22.2f + 4.1f * i);
        glColor3f(0, 0, 1); glVertex2f(62.6f, 24.7f + 3.3f * i);
    }
    glEnd();
    glLineWidth(3);
    glBegin(GL_LINE_STRIP);
    glColor3f(1, 1, 0); glVertex2f(2.2f, 60.1f);
    glColor3f(1, 0, 1); glVertex2f(40.3f, 40.6f);
    glColor3f(0, 1, 1); glVertex2f(61.1f, 61.4f);
    glEnd();
    return case_finish();
}
