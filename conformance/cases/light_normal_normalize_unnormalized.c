/* clause: GL 2.1 §2.11.3 GL_NORMALIZE with identity modelview fixes normals of length 3; mesa-behaviour.md §1.1 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.5f, 0.7f, 0.4f, 1);
    lc_mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);
    lc_light4(GL_LIGHT0, GL_POSITION, -1, 1, 1, 0);
    glEnable(GL_NORMALIZE);
    glTranslatef(0, 0, -3);
    lc_sphere_ns(1.0f, 3.0f);
    return case_finish();
}
