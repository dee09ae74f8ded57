/* clause: GL 2.1 §2.8 DrawArrays of GL_QUADS split (diagonal v0-v2 on llvmpipe); mesa-behaviour.md §4.1 */
#include "quad_split.h"
int main(int argc, char **argv) {
    qs_setup(argc, argv);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, qs_pos);
    glColorPointer(3, GL_FLOAT, 0, qs_col);
    glDrawArrays(GL_QUADS, 0, 4);
    return case_finish();
}
