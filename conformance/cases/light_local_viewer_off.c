/* clause: GL 2.1 §2.14.1 infinite viewer (LOCAL_VIEWER false): h = normalize(L + (0,0,1)), sphere off-centre at eye (1.2,0,-3); mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.3f, 0.3f, 0.5f, 1);
    lc_mat4(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 24.0f);
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 1, 0);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glTranslatef(0.6f, 0, 0);
    lc_sphere_at3(0.7f);
    return case_finish();
}
