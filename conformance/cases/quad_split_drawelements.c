/* clause: GL 2.1 §2.8 DrawElements of GL_QUADS split (diagonal v1-v3 on llvmpipe); mesa-behaviour.md §4.1 */
#include "quad_split.h"
int main(int argc, char **argv) {
    static const GLubyte idx[4] = {0, 1, 2, 3};
    qs_setup(argc, argv);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, qs_pos);
    glColorPointer(3, GL_FLOAT, 0, qs_col);
    glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, idx);
    return case_finish();
}
