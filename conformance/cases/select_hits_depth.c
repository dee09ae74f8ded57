/* clause: GL 2.1 §5.2 selection hit records: one record per name-stack change with a hit, the minimum and maximum window depth of the hit primitives scaled to 0..0xffffffff as Mesa computes them (from clipped vertices, points and lines included), depth range, culling; docs/mesa-findings.md "Pixel path" §11 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 48);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPerspective(60, 64.0 / 48, 1, 30);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    px_select();
    glPushName(1);
    glBegin(GL_TRIANGLES); glVertex3f(-1, -1, -3); glVertex3f(1, -1, -5); glVertex3f(0, 1, -4); glEnd();
    glLoadName(2); glBegin(GL_POINTS); glVertex3f(0.2f, 0.1f, -7.5f); glEnd();
    glLoadName(3); glBegin(GL_LINES); glVertex3f(-0.5f, 0, -2); glVertex3f(0.5f, 0.3f, -25); glEnd();
    glLoadName(4); glBegin(GL_QUADS); glVertex3f(-2, -2, -0.5f); glVertex3f(2, -2, -0.5f); glVertex3f(2, 2, -10); glVertex3f(-2, 2, -10); glEnd();
    glLoadName(5); glBegin(GL_TRIANGLES); glVertex3f(5, 5, 2); glVertex3f(6, 5, 2); glVertex3f(5, 6, 2); glEnd();
    glLoadName(6); glBegin(GL_POINTS); glVertex3f(0, 0, -40); glVertex3f(0, 0, -30); glVertex3f(0, 0, -1); glEnd();
    glLoadName(7); glRasterPos3f(0, 0, -5); glRasterPos3f(0, 0, 5);
    glLoadName(8); glRectf(-0.1f, -0.1f, 0.1f, 0.1f);
    glPopName();
    px_sel_dump("perspective scene", glRenderMode(GL_RENDER));
    glDepthRange(0.25, 0.75);
    px_select(); glPushName(11);
    glBegin(GL_TRIANGLES); glVertex3f(-1, -1, -3); glVertex3f(1, -1, -5); glVertex3f(0, 1, -4); glEnd();
    glLoadName(12); glBegin(GL_POINTS); glVertex3f(0.2f, 0.1f, -1.0001f); glVertex3f(0.2f, 0.1f, -29.999f); glEnd();
    px_sel_dump("depth range .25-.75", glRenderMode(GL_RENDER));
    glDepthRange(0, 1);
    glEnable(GL_CULL_FACE);
    px_select(); glPushName(21);
    glBegin(GL_TRIANGLES); glVertex3f(-1, -1, -3); glVertex3f(1, -1, -5); glVertex3f(0, 1, -4); glEnd();
    glLoadName(22); glBegin(GL_TRIANGLES); glVertex3f(-1, -1, -3); glVertex3f(0, 1, -4); glVertex3f(1, -1, -5); glEnd();
    px_sel_dump("culled back face", glRenderMode(GL_RENDER));
    return case_finish();
}
