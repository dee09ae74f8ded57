/* clause: GL 2.1 §3.4.2 line stipple counter: reset for each GL_LINES segment and each glBegin of a strip or loop, continued along a strip and a loop's closing segment, across separate glBegin/glEnd strips, and in glDrawArrays; docs/mesa-findings.md "Line stipple" */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 64);
    case_window_ortho();
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(1, 0x0F3F);
    glColor3f(1, 1, 0);
    glBegin(GL_LINES);
    for (int i = 0; i < 4; i++) { glVertex2f(2.5f + 11.3f * i, 3.5f); glVertex2f(12.8f + 11.3f * i, 5.5f); }
    glEnd();
    glColor3f(0, 1, 1);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < 6; i++) glVertex2f(2.3f + 9.1f * i, 10.5f + (i & 1) * 6.2f);
    glEnd();
    glBegin(GL_LINE_STRIP);
    glVertex2f(60.2f, 10.3f); glVertex2f(70.1f, 16.6f);
    glEnd();
    glBegin(GL_LINE_STRIP);
    glVertex2f(70.1f, 16.6f); glVertex2f(93.4f, 11.2f);
    glEnd();
    glColor3f(1, 0, 1);
    glBegin(GL_LINE_LOOP);
    glVertex2f(4.2f, 22.4f); glVertex2f(40.6f, 23.1f); glVertex2f(38.2f, 44.7f); glVertex2f(6.3f, 41.2f);
    glEnd();
    glLineWidth(3);
    glLineStipple(2, 0x33FF);
    glColor3f(0.5f, 1, 0.5f);
    glBegin(GL_LINE_LOOP);
    glVertex2f(50.2f, 22.4f); glVertex2f(90.6f, 24.1f); glVertex2f(70.2f, 46.7f);
    glEnd();
    glLineWidth(1);
    static const GLfloat v[10] = {2.6f, 50.3f, 30.3f, 60.6f, 50.2f, 50.1f, 70.7f, 61.2f, 93.5f, 52.4f};
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, v);
    glColor3f(1, 0.5f, 0);
    glDrawArrays(GL_LINE_STRIP, 0, 5);
    glDrawArrays(GL_LINES, 1, 2);
    return case_finish();
}
