/* clause: GL 2.1 §2.14.7 flat GL_QUADS: v3 colours both halves; mesa-behaviour.md §4.1 */
#include "quad_split.h"
int main(int argc, char **argv) {
    static const int order[4] = {0, 1, 2, 3};
    qs_setup(argc, argv);
    glShadeModel(GL_FLAT);
    qs_immediate(GL_QUADS, order, 4);
    return case_finish();
}
