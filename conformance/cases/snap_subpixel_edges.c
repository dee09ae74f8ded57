/* clause: mesa-behaviour.md §4.2 positions round to nearest even on a 1/256-px grid: an edge at 2.5+1/512 still hits the centre at 2.5, one at 2.5+1/512+1e-5 does not */
#include "case.h"
static void rect(float x0, float y0, float x1, float y1) {
    glBegin(GL_TRIANGLES);
    glVertex2f(x0, y0); glVertex2f(x1, y0); glVertex2f(x1, y1);
    glVertex2f(x0, y0); glVertex2f(x1, y1); glVertex2f(x0, y1);
    glEnd();
}
int main(int argc, char **argv) {
    static const float off[8] = {0, 1.0f / 1024, 1.0f / 512, 1.0f / 512 + 1e-5f, 1.0f / 256, -1.0f / 1024, -1.0f / 512, -1.0f / 512 - 1e-5f};
    case_begin(argc, argv, 32, 32);
    case_window_ortho();
    glColor3f(1, 1, 1);
    for (int i = 0; i < 8; i++) rect(2.5f + off[i], 1.0f + 3 * i, 12.0f, 3.0f + 3 * i);   /* left edges */
    for (int i = 0; i < 8; i++) rect(16.0f, 1.0f + 3 * i, 26.5f + off[i], 3.0f + 3 * i);  /* right edges */
    for (int i = 0; i < 8; i++) {
        GLubyte l[4], r[4];
        glReadPixels(2, 1 + 3 * i, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, l);
        glReadPixels(26, 1 + 3 * i, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, r);
        printf("offset %+.7f: left-edge pixel %d, right-edge pixel %d\n", off[i], l[0] > 0, r[0] > 0);
    }
    return case_finish();
}
