/* clause: GL 2.1 §5.4 display list replay of GL_QUADS (diagonal v1-v3 on llvmpipe); mesa-behaviour.md §4.1 */
#include "quad_split.h"
int main(int argc, char **argv) {
    static const int order[4] = {0, 1, 2, 3};
    qs_setup(argc, argv);
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    qs_immediate(GL_QUADS, order, 4);
    glEndList();
    glCallList(list);
    return case_finish();
}
