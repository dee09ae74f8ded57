/* Helpers for the OSMesa API cases (osmesa_*.c), which create their own contexts and buffers: a small
 * test scene and conversion of a user buffer into the RGBA8 PAM the runner compares.
 * mesa-behaviour.md §5 OSMesa API surface. */
#ifndef FIXEDGL_OSMESA_CASE_H
#define FIXEDGL_OSMESA_CASE_H
#include "case.h"

/* A cleared background and a smooth triangle, drawn into the current context's w×h viewport. */
static void om_scene(int w, int h) {
    glViewport(0, 0, w, h);
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0, 0, 1); glVertex2f(-0.9f, -0.9f);
    glColor4f(0, 1, 0, 0.5f); glVertex2f(0.8f, -0.6f);
    glColor4f(1, 1, 1, 0); glVertex2f(-0.4f, 0.9f);
    glEnd();
    glFinish();
}

/* Writes `px` (w×h RGBA8, bottom row first) to argv[1] if given. */
static void om_write(int argc, char **argv, const unsigned char *px, int w, int h) {
    if (argc > 1) case_write_pam(argv[1], px, w, h);
}

/* Prints bytes [0, n) of a buffer as hex. */
static void om_hex(const char *what, const void *p, int n) {
    printf("%s:", what);
    for (int i = 0; i < n; i++) printf(" %02x", ((const unsigned char *)p)[i]);
    printf("\n");
}
#endif
