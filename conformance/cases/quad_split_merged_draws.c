/* clause: GL 2.1 §2.6.1, §2.12 two consecutive glBegin(GL_QUADS) blocks, the first needing clipping, no flush between: observed on llvmpipe, both split v1-v3 (as one draw); mesa-behaviour.md §4.1 quad split, clipping */
#include "quad_split.h"
int main(int argc, char **argv) {
    static const int order[4] = {0, 1, 2, 3};
    case_begin(argc, argv, 64, 64);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; i++) {
        static const GLfloat p[4][2] = {{-1.6f, -0.8f}, {0.9f, -0.9f}, {0.85f, 0.9f}, {-0.7f, 0.8f}};
        glColor3fv(qs_col[order[i]]);
        glVertex2fv(p[i]);
    }
    glEnd();
    /* no flush here (compare quad_split_clipped, which flushes) */
    glBegin(GL_QUADS); /* the same quad, unclipped, in the top-right corner for comparison */
    for (int i = 0; i < 4; i++) {
        static const GLfloat p[4][2] = {{0.3f, 0.3f}, {0.98f, 0.32f}, {0.97f, 0.97f}, {0.35f, 0.95f}};
        glColor3fv(qs_col[order[i]]);
        glVertex2fv(p[i]);
    }
    glEnd();
    for (int x = 1; x < 64; x += 9) case_print_pixel(x, 30);
    return case_finish();
}
