/* clause: GL 2.1 §2.14.1/§3.5.1 facing is decided in window space: a mirrored projection makes the outside back-facing, so two-sided lighting uses the back material; mesa-behaviour.md §1.3 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_sphere_view();
    glMatrixMode(GL_PROJECTION);
    glScalef(-1, 1, 1);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 1.0f, 0.6f, 0.2f, 1);
    lc_mat4(GL_BACK, GL_DIFFUSE, 0.3f, 0.5f, 1.0f, 1);
    lc_mat4(GL_BACK, GL_AMBIENT, 0.3f, 0.3f, 0.3f, 1);
    lc_model4(GL_LIGHT_MODEL_AMBIENT, 1, 1, 1, 1);
    lc_light4(GL_LIGHT0, GL_POSITION, 1, 1, 1, 0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    /* left half: the -n side faces away from the light (back ambient only); right half: normals inverted */
    glViewport(0, 0, 32, 64);
    lc_sphere_at3(1.0f);
    glViewport(32, 0, 32, 64);
    glPushMatrix();
    glTranslatef(0, 0, -3);
    lc_sphere_ns(1.0f, -1.0f);
    glPopMatrix();
    return case_finish();
}
