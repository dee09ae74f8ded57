/* clause: GL 2.1 §2.14.1 a gluSphere (GL_QUAD_STRIP slices, GLU normals) lit by a positional light with specular; mesa-behaviour.md §1.2, §4.1 quad-strip split */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.7f, 0.5f, 0.3f, 1);
    lc_mat4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 25.0f);
    lc_light4(GL_LIGHT0, GL_POSITION, -2, 2, 1, 1);
    GLUquadric *q = gluNewQuadric();
    glTranslatef(0, 0, -3);
    glRotatef(-70, 1, 0, 0);
    gluSphere(q, 1.0, 20, 14);
    gluDeleteQuadric(q);
    return case_finish();
}
