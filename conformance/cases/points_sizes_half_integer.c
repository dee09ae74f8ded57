/* clause: GL 2.1 §3.3 points of size 1..5 at half-integer (pixel-centre) and quarter positions; mesa-behaviour.md §4.4 llvmpipe points */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    case_window_ortho();
    for (int s = 1; s <= 5; s++) {
        glPointSize((float)s);
        glBegin(GL_POINTS);
        glColor3f(1, s / 5.0f, 0);
        glVertex2f(6.5f + 11 * (s - 1), 8.5f);
        glColor3f(0, s / 5.0f, 1);
        glVertex2f(6.25f + 11 * (s - 1), 22.75f);
        glEnd();
    }
    return case_finish();
}
