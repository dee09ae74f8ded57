/* clause: GL 2.1 §3.5.1 culling of quads, quad strips and polygons by facing; mesa-behaviour.md §4.1 face/cull */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glEnable(GL_CULL_FACE);
    glBegin(GL_QUADS);   /* one CCW, one CW */
    glColor3f(1, 0, 0); glVertex2f(-0.9f, -0.9f); glVertex2f(-0.1f, -0.9f); glVertex2f(-0.1f, -0.1f); glVertex2f(-0.9f, -0.1f);
    glColor3f(0, 1, 0); glVertex2f(0.1f, -0.9f); glVertex2f(0.1f, -0.1f); glVertex2f(0.9f, -0.1f); glVertex2f(0.9f, -0.9f);
    glEnd();
    glBegin(GL_QUAD_STRIP); /* alternate quads keep the strip's winding */
    glColor3f(0, 0, 1);
    glVertex2f(-0.9f, 0.1f); glVertex2f(-0.9f, 0.5f); glVertex2f(-0.4f, 0.1f); glVertex2f(-0.4f, 0.5f);
    glVertex2f(0.1f, 0.1f); glVertex2f(0.1f, 0.5f);
    glEnd();
    glBegin(GL_POLYGON); /* clockwise: culled */
    glColor3f(1, 1, 0); glVertex2f(0.3f, 0.9f); glVertex2f(0.9f, 0.9f); glVertex2f(0.9f, 0.6f); glVertex2f(0.3f, 0.6f);
    glEnd();
    glBegin(GL_TRIANGLE_STRIP); /* strips alternate vertex order but keep facing */
    glColor3f(0, 1, 1);
    glVertex2f(-0.9f, 0.6f); glVertex2f(-0.9f, 0.9f); glVertex2f(-0.5f, 0.6f); glVertex2f(-0.5f, 0.9f); glVertex2f(-0.1f, 0.6f);
    glEnd();
    return case_finish();
}
