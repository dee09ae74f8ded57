/* clause: GL 2.1 §3.4.2 GL_LINE_SMOOTH: llvmpipe's antialiased lines (draw_pipe_aaline quads with coverage alpha) of widths 1 to 6 at several angles, blended, strips, a stippled smooth line and a zero-length line; docs/mesa-findings.md "Smooth lines" */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 64);
    case_window_ortho();
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LINE_SMOOTH);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    static const float w[6] = {1, 1.5f, 2, 3, 4.4f, 6};
    for (int i = 0; i < 6; i++) {
        glLineWidth(w[i]);
        glBegin(GL_LINES);
        glColor4f(1, 1, 0.2f * i, 1); glVertex2f(2.3f + 15 * i, 2.6f);
        glColor4f(0.2f, 0.5f, 1, 0.8f); glVertex2f(12.1f + 15 * i, 30.3f - 3.1f * i);
        glColor4f(1, 0.3f, 0.3f, 1); glVertex2f(1.4f, 34.2f + 4.2f * i);
        glColor4f(0.3f, 1, 0.3f, 1); glVertex2f(46.6f, 36.1f + 3.6f * i);
        glEnd();
    }
    glLineWidth(2);
    glBegin(GL_LINE_STRIP);
    glColor3f(1, 1, 1);
    glVertex2f(50.2f, 36.3f); glVertex2f(70.6f, 60.1f); glVertex2f(93.3f, 40.4f); glVertex2f(60.1f, 44.7f);
    glEnd();
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x0F0F);
    glBegin(GL_LINES);
    glColor3f(0, 1, 1); glVertex2f(50.5f, 62.2f); glVertex2f(94.1f, 55.6f);
    glEnd();
    glDisable(GL_LINE_STIPPLE);
    glBegin(GL_LINES);
    glColor3f(1, 0, 1); glVertex2f(90.5f, 10.5f); glVertex2f(90.5f, 10.5f);
    glEnd();
    glDisable(GL_BLEND);
    glLineWidth(3);
    glBegin(GL_LINES);
    glColor4f(1, 0.5f, 0, 0.5f); glVertex2f(60.2f, 24.1f); glVertex2f(93.6f, 29.4f);
    glEnd();
    case_print_pixel(75, 26);
    case_print_pixel(75, 28);
    case_print_pixel(90, 10);
    printf("GL_LINE_SMOOTH %d\n", glIsEnabled(GL_LINE_SMOOTH));
    return case_finish();
}
