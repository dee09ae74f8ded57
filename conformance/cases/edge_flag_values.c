/* clause: GL 2.1 §2.6.2 glEdgeFlag, §3.5.4 polygon edges; Mesa stores (GLfloat) flag and glGet (get.c) and the draw module (draw_llvm.c) test it for == 1.0: glEdgeFlag(7) reads back GL_FALSE and hides the edge; docs/mesa-findings.md "Between glBegin and glEnd" */
#include "case.h"
static void show(const char *tag) {
    GLboolean b = 9; GLint i = 9; GLfloat f = 9;
    glGetBooleanv(GL_EDGE_FLAG, &b); glGetIntegerv(GL_EDGE_FLAG, &i); glGetFloatv(GL_EDGE_FLAG, &f);
    printf("%s: boolean %d integer %d float %g\n", tag, b, i, f);
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 48, 16);
    show("default");
    glEdgeFlag(7); show("glEdgeFlag(7)");
    glEdgeFlag(0); show("glEdgeFlag(0)");
    glEdgeFlag(1); show("glEdgeFlag(1)");
    glEdgeFlag(255); show("glEdgeFlag(255)");
    GLboolean seven = 7; glEdgeFlagv(&seven); show("glEdgeFlagv(&7)");
    glEdgeFlag(GL_TRUE);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 48, 0, 16, -1, 1); glMatrixMode(GL_MODELVIEW);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    GLboolean flags[3] = {1, 7, 2};
    for (int k = 0; k < 3; k++) {
        glEdgeFlag(flags[k]);
        glBegin(GL_TRIANGLES);
        glVertex2f(2 + 16 * k, 2); glVertex2f(14 + 16 * k, 2); glVertex2f(2 + 16 * k, 14);
        glEnd();
    }
    glBegin(GL_QUADS);
    glEdgeFlag(1); glVertex2f(20, 4);
    glEdgeFlag(7); glVertex2f(28, 4);
    glEdgeFlag(1); glVertex2f(28, 12);
    glEdgeFlag(7); glVertex2f(20, 12);
    glEnd();
    glNewList(1, GL_COMPILE); glEdgeFlag(7); glEndList();
    glEdgeFlag(1); glCallList(1); show("glEdgeFlag(7) from a list");
    return case_finish();
}
