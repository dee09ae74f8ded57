/* clause: GL 2.1 §2.14.2 glMaterial inside glBegin/glEnd is legal and changes the material per vertex (smooth-shaded triangles); mesa-behaviour.md §2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.25f, 0.25f, 0.25f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glNormal3f(0, 0, 1);
    glBegin(GL_TRIANGLES);
    lc_mat4(GL_FRONT, GL_DIFFUSE, 1, 0, 0, 1);
    glVertex3f(-0.9f, -0.9f, -3);
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0, 1, 0, 1);
    glVertex3f(0.9f, -0.9f, -3);
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0, 0, 1, 1);
    glVertex3f(-0.9f, 0.9f, -3);
    lc_mat4(GL_FRONT, GL_DIFFUSE, 1, 1, 0, 1);
    glVertex3f(0.95f, -0.8f, -3);
    lc_mat4(GL_FRONT, GL_EMISSION, 0, 0, 0.5f, 1);
    glVertex3f(0.95f, 0.95f, -3);
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.2f, 0.2f, 0.2f, 1);
    glVertex3f(-0.8f, 0.95f, -3);
    glEnd();
    case_errors("glMaterial inside Begin/End");
    GLfloat m[4];
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, m);
    lc_print("front diffuse after", m, 4);
    glGetMaterialfv(GL_FRONT, GL_EMISSION, m);
    lc_print("front emission after", m, 4);
    return case_finish();
}
