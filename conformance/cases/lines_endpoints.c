/* clause: GL 2.1 §3.4.1 diamond-exit rule: first pixel drawn, last not, for ends at pixel centres; mesa-behaviour.md §4.4 llvmpipe lines */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    case_window_ortho();
    glBegin(GL_LINES);
    glColor3f(1, 0, 0); glVertex2f(1.5f, 1.5f); glVertex2f(13.5f, 1.5f);     /* lights x=1..12 */
    glColor3f(0, 1, 0); glVertex2f(20.5f, 8.5f); glVertex2f(20.5f, 1.5f);    /* lights y=2..8 */
    glColor3f(0, 0, 1); glVertex2f(13.5f, 4.5f); glVertex2f(1.5f, 4.5f);     /* right to left */
    glColor3f(1, 1, 0); glVertex2f(24.5f, 1.5f); glVertex2f(24.5f, 9.5f);    /* upward */
    glColor3f(1, 0, 1); glVertex2f(2.0f, 12.0f); glVertex2f(14.0f, 18.0f);   /* integer ends */
    glColor3f(0, 1, 1); glVertex2f(3.5f, 28.5f); glVertex2f(15.5f, 16.5f);   /* exact diagonal */
    glColor3f(1, 1, 1); glVertex2f(28.2f, 12.3f); glVertex2f(28.2f, 12.3f);  /* zero length */
    glEnd();
    for (int x = 0; x < 15; x++) {
        GLubyte p[4];
        glReadPixels(x, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
        printf("%d", p[0] > 0);
    }
    printf(" <- row 1\n");
    return case_finish();
}
