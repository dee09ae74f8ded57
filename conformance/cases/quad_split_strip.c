/* clause: GL 2.1 §2.6.1 GL_QUAD_STRIP split along s0-s3; mesa-behaviour.md §4.1 */
#include "quad_split.h"
int main(int argc, char **argv) {
    static const int order[4] = {0, 1, 3, 2};
    qs_setup(argc, argv);
    qs_immediate(GL_QUAD_STRIP, order, 4);
    return case_finish();
}
