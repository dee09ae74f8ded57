/* Shared geometry for the primitive × shading cases (prim_*.c): one primitive type drawn in a 64×64 window
 * with glOrtho(0,64,0,64), 1 px = 1 unit, with a distinct colour per vertex, so smooth interpolation and the
 * flat-shading provoking vertex (GL 2.1 §2.14.7, table 2.12) are both visible. Vertex positions avoid pixel
 * centres and half-integers so the image does not hinge on tie rules (mesa-behaviour.md §6). */
#ifndef FIXEDGL_PRIM_H
#define FIXEDGL_PRIM_H
#include "case.h"

/* A convex octagon, counter-clockwise. */
static const float prim_ring[8][2] = {
    {32.3f, 3.2f}, {52.1f, 11.7f}, {60.6f, 31.4f}, {52.3f, 51.9f},
    {31.7f, 60.8f}, {11.2f, 52.4f}, {3.4f, 32.2f}, {11.6f, 11.3f},
};
/* Two rows for strips: bottom b0..b3 and top t0..t3, in zigzag order b0,t0,b1,t1,... */
static const float prim_band[8][2] = {
    {4.3f, 10.2f}, {6.1f, 52.7f}, {21.7f, 6.4f}, {23.2f, 57.3f},
    {40.2f, 9.1f}, {42.6f, 54.2f}, {59.4f, 7.3f}, {58.3f, 55.6f},
};
/* Two separate quads, each counter-clockwise. */
static const float prim_quads[8][2] = {
    {4.2f, 6.3f}, {29.6f, 4.1f}, {27.3f, 58.2f}, {6.7f, 55.4f},
    {35.3f, 8.6f}, {60.2f, 5.2f}, {58.7f, 59.3f}, {36.1f, 52.2f},
};
static const float prim_colour[8][3] = {
    {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}, {1, 0.5f, 0}, {0.5f, 0, 1},
};

/* Draws `count` vertices of `geom` as `mode` with `shade`, point size / line width `size`. */
static int prim_case(int argc, char **argv, GLenum mode, GLenum shade, const float (*geom)[2], int count, float size) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(shade);
    glPointSize(size);
    glLineWidth(size);
    glBegin(mode);
    for (int i = 0; i < count; i++) {
        glColor3fv(prim_colour[i]);
        glVertex2fv(geom[i]);
    }
    glEnd();
    case_errors("draw");
    return case_finish();
}
#endif
