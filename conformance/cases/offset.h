/* Polygon-offset cases (offset_*.c): helpers that print window depth as text. GL 2.1 §3.5.5;
 * docs/mesa-findings.md "Polygon offset". */
#ifndef FIXEDGL_OFFSET_H
#define FIXEDGL_OFFSET_H
#include "case.h"
/* Prints the depth at window pixel (x, y) as GL_UNSIGNED_INT. */
static void offset_print_depth(int x, int y) {
    GLuint z;
    glReadPixels(x, y, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
    printf("depth %d,%d: 0x%08x\n", x, y, z);
}
/* A sloped triangle: z runs from za to zb across x and by zc along y (object z, ortho -1..1). */
static void offset_tri(float x0, float y0, float s, float za, float zb, float zc) {
    glBegin(GL_TRIANGLES);
    glVertex3f(x0, y0, za);
    glVertex3f(x0 + s, y0 + 0.37f, zb);
    glVertex3f(x0 + 0.21f, y0 + s, zc);
    glEnd();
}
#endif
