/* clause: GL 2.1 §3.5.1 mesh with every vertex on a pixel centre: no gaps, no double hits; mesa-behaviour.md §4.2 */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    for (int j = 0; j < 7; j++)
        for (int i = 0; i < 7; i++) {
            float x0 = 4.5f + 8 * i, y0 = 4.5f + 8 * j, x1 = x0 + 8, y1 = y0 + 8;
            float dx = ((i + j) & 1) ? 3 : 0; /* some cells skewed to get sloped shared edges */
            glColor4f(0.25f, 0, 0, 1);
            glVertex2f(x0, y0); glVertex2f(x1, y0); glVertex2f(x1 - dx, y1);
            glColor4f(0, 0.25f, 0, 1);
            glVertex2f(x0, y0); glVertex2f(x1 - dx, y1); glVertex2f(x0, y1);
        }
    glEnd();
    return case_finish();
}
