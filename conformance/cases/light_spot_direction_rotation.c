/* clause: GL 2.1 §2.14.1 spot direction set under RotY(45): (0,0,-1) becomes (-0.7071,0,-0.7071) in eye space, aimed at the sphere; mesa-behaviour.md §2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.8f, 0.6f, 1);
    lc_mat4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 16.0f);
    lc_light4(GL_LIGHT0, GL_POSITION, 2.0f, 0.3f, -1.0f, 1); /* right of and in front of the sphere */
    glRotatef(45, 0, 1, 0);
    lc_light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0, 0, -1, 0);
    glLoadIdentity();
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 25.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0f);
    GLfloat d[4];
    glGetLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
    lc_print("spot direction", d, 3);
    lc_sphere_at3(1.0f);
    return case_finish();
}
