/* clause: GL 2.1 §2.14.1 lighting on with no light enabled: the colour is e_m + a_cs·a_cm (default light model, default material: 0.04); mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glColor4f(1, 0, 0, 1); /* ignored */
    lc_model4(GL_LIGHT_MODEL_AMBIENT, 0.2f, 0.6f, 1.0f, 1);
    lc_mat4(GL_FRONT, GL_AMBIENT, 1.0f, 1.0f, 0.5f, 1);
    lc_sphere_at3(1.0f);
    return case_finish();
}
