/* Clipping cases (clip_*.c): one smooth triangle crossing one clip plane, ortho -1..1 in x, y and z, in a
 * 64×64 window; the case prints a row of pixels so the interpolated colours at the clipped edge compare as
 * text too (GL 2.1 §2.12 clipping; mesa-behaviour.md §4.1 clipping). */
#ifndef FIXEDGL_CLIP_H
#define FIXEDGL_CLIP_H
#include "case.h"
static int clip_case(int argc, char **argv, const float v[3][4], int row) {
    case_begin(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex4fv(v[0]);
    glColor3f(0, 1, 0); glVertex4fv(v[1]);
    glColor3f(0, 0, 1); glVertex4fv(v[2]);
    glEnd();
    for (int x = 1; x < 64; x += 7) case_print_pixel(x, row);
    return case_finish();
}
#endif
