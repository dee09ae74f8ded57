/* clause: GL 2.1 §3.5.5 polygon offset of zero-area triangles drawn in GL_LINE mode with GL_POLYGON_OFFSET_LINE: the draw module divides by a zero determinant (infinite or NaN offset) and the edges are drawn at depth 1.0; docs/mesa-findings.md "polygon offset" */
#include "offset.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    case_window_ortho();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(1, 1);
    glBegin(GL_TRIANGLES);
    glColor3f(1,1,0);
    glVertex3f(2.5f, 2.5f, 0.2f); glVertex3f(12.5f, 12.5f, -0.3f); glVertex3f(22.5f, 22.5f, 0.1f);
    glVertex3f(2.5f, 20.5f, 0.2f); glVertex3f(2.5f, 20.5f, -0.3f); glVertex3f(22.5f, 28.5f, 0.1f);
    glEnd();
    for (int i = 2; i < 23; i += 4) offset_print_depth(i, i);
    offset_print_depth(2, 20); offset_print_depth(12, 24);
    return case_finish();
}
