/* clause: GL 2.1 §2.11.3 GL_RESCALE_NORMAL under RotY(30)·RotX(20)·S(3): the factor 1/|row 3 of MV⁻¹| undoes the uniform scale exactly (compare light_normal_normalize_*); mesa-behaviour.md §1.1 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_RESCALE_NORMAL);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.5f, 0.6f, 1);
    lc_mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 12.0f);
    lc_light4(GL_LIGHT0, GL_POSITION, -1, 1, 1, 0);
    glTranslatef(0, 0, -3);
    glRotatef(30, 0, 1, 0);
    glRotatef(20, 1, 0, 0);
    glScalef(3, 3, 3);
    lc_sphere(1.0f / 3.0f);
    return case_finish();
}
