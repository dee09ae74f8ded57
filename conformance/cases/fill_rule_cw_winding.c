/* clause: GL 2.1 §3.5.1; mesa-behaviour.md §4.2 the tie rule depends on which side the interior lies, not on winding: clockwise squares on half-integer edges fill the same pixels */
#include "case.h"
static void square_cw(float x0, float y0, float x1, float y1) {
    glBegin(GL_TRIANGLES);
    glVertex2f(x0, y0); glVertex2f(x1, y1); glVertex2f(x1, y0);
    glVertex2f(x0, y0); glVertex2f(x0, y1); glVertex2f(x1, y1);
    glEnd();
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    case_window_ortho();
    glColor3f(1, 1, 1);
    square_cw(2.5f, 2.5f, 6.5f, 6.5f);
    glColor3f(1, 0, 0);
    square_cw(9.5f, 2.5f, 10.5f, 3.5f);
    glColor3f(0, 1, 0);
    square_cw(13.5f, 2.5f, 20.5f, 12.5f);
    glColor3f(0, 0, 1);   /* triangle strip, mixed windings */
    glBegin(GL_TRIANGLE_STRIP);
    glVertex2f(2.5f, 16.5f); glVertex2f(2.5f, 28.5f); glVertex2f(14.5f, 16.5f); glVertex2f(14.5f, 28.5f);
    glEnd();
    for (int y = 1; y < 8; y++) {
        printf("row %d:", y);
        for (int x = 1; x < 8; x++) {
            GLubyte p[4];
            glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
            printf(" %d", p[0] > 0);
        }
        printf("\n");
    }
    return case_finish();
}
