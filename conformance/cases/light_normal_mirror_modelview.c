/* clause: GL 2.1 §2.11.3/§3.5.1 a mirroring modelview S(-1,1,1): normals go through the inverse-transpose (x flips), and the window-space winding flips, so with two-sided lighting the outside is lit with the back material; mesa-behaviour.md §1.1, §1.3 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 128, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.6f, 0.2f, 1);
    lc_mat4(GL_BACK, GL_DIFFUSE, 0.2f, 0.6f, 0.9f, 1);
    lc_mat4(GL_BACK, GL_AMBIENT, 0.1f, 0.2f, 0.4f, 1); /* visible where the back side faces away from the light */
    lc_model4(GL_LIGHT_MODEL_AMBIENT, 1, 1, 1, 1);
    lc_light4(GL_LIGHT0, GL_POSITION, 1, 1, 1, 0);
    for (int k = 0; k < 2; k++) {
        glViewport(64 * k, 0, 64, 64);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, k); /* left one-sided, right two-sided */
        glPushMatrix();
        glTranslatef(0, 0, -3);
        glScalef(-1, 1, 1);
        lc_sphere(1.0f);
        glPopMatrix();
    }
    return case_finish();
}
