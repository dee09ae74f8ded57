/* clause: GL 2.1 §2.14.1 + table 6.10: default scene ambient (0.2) × default material ambient (0.2) plus default LIGHT0; mesa-behaviour.md §2 defaults */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_sphere_at3(1.0f);
    return case_finish();
}
