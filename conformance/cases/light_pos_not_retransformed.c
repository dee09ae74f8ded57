/* clause: GL 2.1 §2.14.1 the stored position is not re-transformed when the modelview changes later; mesa-behaviour.md §2 */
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
    lc_light4(GL_LIGHT0, GL_POSITION, 1, 0, 1, 0);
    glTranslatef(0, 0, -3); /* the modelview changes after glLight: the light keeps eye direction (1,0,1) */
    glRotatef(90, 0, 1, 0);
    GLfloat p[4];
    glGetLightfv(GL_LIGHT0, GL_POSITION, p);
    lc_print("position", p, 4);
    lc_sphere(1.0f);
    return case_finish();
}
