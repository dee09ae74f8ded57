/* clause: GL 2.1 §2.12, §3.5.4 user clip planes with glPolygonMode GL_LINE and GL_POINT: the edge the clipper makes along a user plane is drawn (frustum-plane edges are not); docs/mesa-findings.md "User clip planes" */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 48, 0, 48, -1, 1);   /* parts of the polygons leave the view volume too */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    const GLdouble p[4] = {-1, -1, 0, 58.3};
    glClipPlane(GL_CLIP_PLANE0, p);
    glEnable(GL_CLIP_PLANE0);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_POINT);
    glPointSize(2);
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0); glVertex2f(4.3f, 4.6f);
    glColor3f(0, 1, 0); glVertex2f(44.2f, 5.1f);
    glColor3f(0, 0, 1); glVertex2f(52.7f, 40.4f);
    glColor3f(1, 1, 1); glVertex2f(6.1f, 43.2f);
    glEnd();
    glBegin(GL_TRIANGLES);   /* clockwise: back, points */
    glColor3f(1, 1, 0); glVertex2f(10.2f, 20.3f);
    glColor3f(1, 1, 0); glVertex2f(40.1f, 44.6f);
    glColor3f(1, 1, 0); glVertex2f(46.3f, 12.2f);
    glEnd();
    return case_finish();
}
