/* clause: GL 2.1 §3.5.1 polygon rasterization, pixel-centre sampling; mesa-behaviour.md §4.2 tie rule (left and bottom edges in) */
#include "case.h"
static void square(float x0, float y0, float x1, float y1) {
    glBegin(GL_TRIANGLES);
    glVertex2f(x0, y0); glVertex2f(x1, y0); glVertex2f(x1, y1);
    glVertex2f(x0, y0); glVertex2f(x1, y1); glVertex2f(x0, y1);
    glEnd();
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    case_window_ortho();
    glColor3f(1, 1, 1);
    square(2.5f, 2.5f, 6.5f, 6.5f);     /* fills columns 2..5, rows 2..5 */
    glColor3f(1, 0, 0);
    square(9.5f, 2.5f, 10.5f, 3.5f);    /* exactly one pixel centre on each of its edges */
    glColor3f(0, 1, 0);
    square(13.5f, 2.5f, 20.5f, 12.5f);
    glColor3f(0, 0, 1);
    square(2.0f, 16.0f, 9.0f, 23.0f);   /* integer edges: no ties */
    glColor3f(1, 1, 0);
    square(12.25f, 16.75f, 19.75f, 27.25f);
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
