/* clause: GL 2.1 §4.1.8 blending: glBlendFunc source/destination factors on an RGBA8 buffer, result rounded per mesa-behaviour.md §3 float→unorm8 */
#include "case.h"
int main(int argc, char **argv) {
    static const GLenum f[6] = {GL_ONE, GL_ZERO, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_COLOR, GL_ONE_MINUS_DST_ALPHA};
    case_begin(argc, argv, 48, 48);
    case_window_ortho();
    glClearColor(0.2f, 0.4f, 0.6f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    for (int s = 0; s < 6; s++)
        for (int d = 0; d < 6; d++) {
            glBlendFunc(f[s], f[d]);
            glColor4f(0.9f, 0.3f, 0.1f, 0.7f);
            glRectf(8.0f * d, 8.0f * s, 8.0f * d + 8, 8.0f * s + 8);
        }
    for (int s = 0; s < 6; s++) case_print_pixel(4 + 8 * s, 4 + 8 * s);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBegin(GL_TRIANGLES); /* smooth alpha across a triangle */
    glColor4f(1, 1, 1, 0); glVertex2f(2, 2);
    glColor4f(1, 1, 1, 1); glVertex2f(46, 10);
    glColor4f(0, 0, 0, 0.5f); glVertex2f(24, 46);
    glEnd();
    return case_finish();
}
