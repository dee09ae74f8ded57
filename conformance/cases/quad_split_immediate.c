/* clause: GL 2.1 §2.6.1 GL_QUADS split, glBegin/glEnd smooth: diagonal v0-v2 on llvmpipe; mesa-behaviour.md §4.1 */
#include "quad_split.h"
int main(int argc, char **argv) {
    static const int order[4] = {0, 1, 2, 3};
    qs_setup(argc, argv);
    qs_immediate(GL_QUADS, order, 4);
    return case_finish();
}
