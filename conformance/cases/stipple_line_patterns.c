/* clause: GL 2.1 §3.4.2 line stipple: glLineStipple factors 1..256 and patterns on x-major, y-major and diagonal lines, smooth colours; docs/mesa-findings.md "Line stipple" */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 64);
    case_window_ortho();
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LINE_STIPPLE);
    static const struct { GLint f; GLushort p; } s[8] = {
        {1, 0x00FF}, {1, 0x0F0F}, {2, 0x3333}, {3, 0xAAAA}, {1, 0x8001}, {4, 0x1C47}, {0, 0x00F1}, {300, 0x0FF0}};
    for (int i = 0; i < 8; i++) {
        glLineStipple(s[i].f, s[i].p);
        glBegin(GL_LINES);
        glColor3f(1, 0.1f * i, 0); glVertex2f(1.4f, 2.3f + 3.7f * i);
        glColor3f(0, 0.5f, 1); glVertex2f(94.2f, 3.9f + 3.6f * i);
        glColor3f(0, 1, 0.1f * i); glVertex2f(3.2f + 5.1f * i, 32.4f);
        glColor3f(1, 1, 1); glVertex2f(4.7f + 5.6f * i, 62.6f);
        glColor3f(1, 0, 1); glVertex2f(48.3f + 2.2f * i, 33.1f);
        glColor3f(0, 1, 1); glVertex2f(75.6f + 2.4f * i, 62.2f);
        glEnd();
    }
    GLint f, p;
    glGetIntegerv(GL_LINE_STIPPLE_PATTERN, &p);
    glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &f);
    printf("pattern 0x%04x repeat %d enabled %d\n", p, f, glIsEnabled(GL_LINE_STIPPLE));
    return case_finish();
}
