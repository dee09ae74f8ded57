/* clause: GL 2.1 §3.4.1 line strips and loops do not double-draw joints; mesa-behaviour.md §4.4 (blended to show double hits) */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor4f(0.5f, 0.25f, 0.125f, 1);
    glBegin(GL_LINE_STRIP);
    glVertex2f(4.5f, 4.5f); glVertex2f(28.5f, 4.5f); glVertex2f(28.5f, 28.5f); glVertex2f(10.3f, 20.7f);
    glEnd();
    glBegin(GL_LINE_LOOP);
    glVertex2f(36.5f, 36.5f); glVertex2f(60.5f, 36.5f); glVertex2f(60.5f, 60.5f); glVertex2f(36.5f, 60.5f);
    glEnd();
    glBegin(GL_LINE_LOOP);
    glVertex2f(8.2f, 40.1f); glVertex2f(26.7f, 44.9f); glVertex2f(14.3f, 58.6f);
    glEnd();
    return case_finish();
}
