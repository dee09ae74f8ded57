/* clause: GL 2.1 §2.14.1 spot direction uses the upper 3×3 only: a translation in the modelview does not change it; mesa-behaviour.md §2 */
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
    lc_light4(GL_LIGHT0, GL_POSITION, 0.6f, 0.6f, 0, 1);
    glTranslatef(3, 4, 5);
    lc_light4(GL_LIGHT0, GL_SPOT_DIRECTION, -0.2f, -0.2f, -1, 0);
    glLoadIdentity();
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 15.0f);
    GLfloat d[4];
    glGetLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
    lc_print("spot direction", d, 3);
    lc_sphere_at3(1.0f);
    return case_finish();
}
