/* clause: GL 2.1 §2.14 with GL_LIGHTING disabled, lights and materials have no effect (left: lit, right: same state, lighting off); mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    lc_grid(2, 1, 32);
    glEnable(GL_LIGHT0);
    lc_mat4(GL_FRONT, GL_EMISSION, 0.5f, 0.0f, 0.0f, 1);
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.0f, 0.5f, 0.0f, 1);
    glColor4f(0.2f, 0.3f, 0.9f, 1);
    glEnable(GL_LIGHTING);
    lc_cell(0, 0, 0, 0, -3, 1, 0);
    glDisable(GL_LIGHTING);
    lc_cell(1, 0, 0, 0, -3, 1, 0);
    printf("lighting enabled %d\n", glIsEnabled(GL_LIGHTING));
    return case_finish();
}
