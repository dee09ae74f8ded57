/* clause: GL 2.1 §3.5.4 glPolygonMode GL_LINE and GL_POINT for front and back faces */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_POINT);
    glPointSize(3);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(4.3f, 4.2f);
    glColor3f(0, 1, 0); glVertex2f(28.6f, 6.1f);
    glColor3f(0, 0, 1); glVertex2f(12.2f, 28.7f);
    glColor3f(1, 1, 0); glVertex2f(36.3f, 4.2f);   /* clockwise: back */
    glColor3f(0, 1, 1); glVertex2f(44.2f, 28.7f);
    glColor3f(1, 0, 1); glVertex2f(60.6f, 6.1f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_QUADS);
    glColor3f(1, 1, 1);
    glVertex2f(6.5f, 36.5f); glVertex2f(30.5f, 36.5f); glVertex2f(30.5f, 60.5f); glVertex2f(6.5f, 60.5f);
    glEnd();
    GLint pm[2];
    glGetIntegerv(GL_POLYGON_MODE, pm);
    printf("GL_POLYGON_MODE 0x%04x 0x%04x\n", pm[0], pm[1]);
    return case_finish();
}
