/* clause: GL 3.2 ProvokingVertex FIRST does not apply to quads (QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION false); mesa-behaviour.md §4.1 */
#include "prim.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glShadeModel(GL_FLAT);
    glProvokingVertex(GL_FIRST_VERTEX_CONVENTION);
    glBegin(GL_QUADS);
    for (int i = 0; i < 8; i++) {
        glColor3fv(prim_colour[i]);
        glVertex2fv(prim_quads[i]);
    }
    glEnd();
    GLboolean q;
    glGetBooleanv(GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION, &q);
    printf("GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION: %d\n", q);
    return case_finish();
}
