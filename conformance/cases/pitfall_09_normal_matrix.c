/* clause: peers.md §4 pitfall 9 (normal matrix inverse bugs); GL 2.1 §2.11.3: normals use the inverse-transpose of the upper 3×3 (here RotZ(30)·S(1.6,0.6,1)·RotY(40) with NORMALIZE); mesa-behaviour.md §1.1 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.5f, 0.7f, 0.9f, 1);
    lc_mat4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    lc_light4(GL_LIGHT0, GL_POSITION, 1, 1, 1.5f, 0);
    glTranslatef(0, 0, -3);
    glRotatef(30, 0, 0, 1);
    glScalef(1.6f, 0.6f, 1.0f);
    glRotatef(40, 0, 1, 0);
    lc_sphere(0.8f);
    return case_finish();
}
