/* clause: GL 2.1 §3.5.1; mesa-behaviour.md §4.2 vertices snapped to 1/256 px: a 1/512-px sliver draws nothing, a 1/256-px one draws its bottom-edge centres */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    case_window_ortho();
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES);
    /* height 1/512 around the centre row y=4.5 */
    glVertex2f(2.5f, 4.5f); glVertex2f(28.5f, 4.5f); glVertex2f(28.5f, 4.5f + 1.0f / 512);
    /* height 1/256 with the bottom edge on the centre row y=8.5 */
    glVertex2f(2.5f, 8.5f); glVertex2f(28.5f, 8.5f); glVertex2f(28.5f, 8.5f + 1.0f / 256);
    /* zero-area (collinear) triangle */
    glVertex2f(2.5f, 12.5f); glVertex2f(15.5f, 12.5f); glVertex2f(28.5f, 12.5f);
    /* thin sloped sliver */
    glVertex2f(1.2f, 16.1f); glVertex2f(30.7f, 24.3f); glVertex2f(30.7f, 24.32f);
    glEnd();
    for (int y = 3; y < 14; y++) {
        int n = 0;
        for (int x = 0; x < 32; x++) {
            GLubyte p[4];
            glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
            n += p[0] > 0;
        }
        printf("row %d: %d pixels\n", y, n);
    }
    return case_finish();
}
