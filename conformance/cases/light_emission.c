/* clause: GL 2.1 §2.14.1 emission term e_m (added unlit, with no light enabled); mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_EMISSION, 0.8f, 0.4f, 0.2f, 1);
    lc_sphere_at3(1.0f);
    return case_finish();
}
