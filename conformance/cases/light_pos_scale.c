/* clause: GL 2.1 §2.14.1 light position multiplied by a scale S(0.5) at glLight time; mesa-behaviour.md §2 */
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
    glTranslatef(0, 0, -3);
    glScalef(0.5f, 0.5f, 0.5f);
    lc_light4(GL_LIGHT0, GL_POSITION, 2.4f, 2.4f, 3.0f, 1); /* eye (1.2,1.2,-1.5) */
    glLoadIdentity();
    lc_sphere_at3(1.0f);
    return case_finish();
}
