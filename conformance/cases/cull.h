/* Culling cases (cull_*.c): a counter-clockwise (red→green→blue) and a clockwise (yellow→cyan→magenta)
 * triangle, a line and a point, under the culling state the case sets up. GL 2.1 §3.5.1 polygon facing and
 * culling; mesa-behaviour.md §4.1 face/cull (lines and points are never culled). */
#ifndef FIXEDGL_CULL_H
#define FIXEDGL_CULL_H
#include "case.h"
static void cull_scene(void) {
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(-0.9f, -0.8f);
    glColor3f(0, 1, 0); glVertex2f(-0.1f, -0.7f);
    glColor3f(0, 0, 1); glVertex2f(-0.5f, 0.6f);
    glColor3f(1, 1, 0); glVertex2f(0.1f, -0.7f);
    glColor3f(0, 1, 1); glVertex2f(0.5f, 0.6f);
    glColor3f(1, 0, 1); glVertex2f(0.9f, -0.8f);
    glEnd();
    glBegin(GL_LINES);
    glColor3f(1, 1, 1); glVertex2f(-0.9f, 0.85f); glVertex2f(0.9f, 0.8f);
    glEnd();
    glPointSize(3);
    glBegin(GL_POINTS);
    glColor3f(1, 0.5f, 0); glVertex2f(0.02f, 0.4f);
    glEnd();
    GLint mode, face;
    glGetIntegerv(GL_CULL_FACE_MODE, &mode);
    glGetIntegerv(GL_FRONT_FACE, &face);
    printf("GL_CULL_FACE %d GL_CULL_FACE_MODE 0x%04x GL_FRONT_FACE 0x%04x\n", glIsEnabled(GL_CULL_FACE), mode, face);
}
#endif
