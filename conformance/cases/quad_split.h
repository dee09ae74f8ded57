/* One smooth quad with four distinct corner colours, drawn through a chosen path, so the diagonal it is split
 * along shows (mesa-behaviour.md §4.1 triangle decomposition table; GL 2.1 §2.6.1 leaves it open). */
#ifndef FIXEDGL_QUAD_SPLIT_H
#define FIXEDGL_QUAD_SPLIT_H
#include "case.h"
static const GLfloat qs_pos[4][2] = {{6.2f, 5.3f}, {57.4f, 7.1f}, {59.1f, 58.3f}, {4.6f, 56.2f}};
static const GLfloat qs_col[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
static void qs_setup(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glClear(GL_COLOR_BUFFER_BIT);
}
static void qs_immediate(GLenum mode, const int *order, int n) {
    glBegin(mode);
    for (int i = 0; i < n; i++) {
        glColor3fv(qs_col[order[i]]);
        glVertex2fv(qs_pos[order[i]]);
    }
    glEnd();
}
#endif
