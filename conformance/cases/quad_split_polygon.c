/* clause: GL 2.1 §2.6.1 GL_POLYGON of four vertices: fan around v0; mesa-behaviour.md §4.1 */
#include "quad_split.h"
int main(int argc, char **argv) {
    static const int order[4] = {1, 2, 3, 0};
    qs_setup(argc, argv);
    qs_immediate(GL_POLYGON, order, 4);
    return case_finish();
}
