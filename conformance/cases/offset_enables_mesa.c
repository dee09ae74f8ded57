/* clause: GL 2.1 §3.5.5 polygon offset enables; docs/mesa-findings.md "Polygon offset": llvmpipe's set-up offsets filled polygons when any of the three enables is on; GL_LINE/GL_POINT polygons are offset per vertex by the draw module with the enable of their mode; GL_LINES/GL_POINTS are never offset */
#include "offset.h"
int main(int argc, char **argv) {
    case_begin_ext(argc, argv, 64, 64, 16, 0);
    case_window_ortho();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPolygonOffset(1.5f, 4);
    const GLenum caps[3] = {GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT};
    for (int i = 0; i < 3; i++) {
        glEnable(caps[i]);
        glColor3f(1, 0.3f * i, 0);
        offset_tri(2.3f + 20 * i, 2.6f, 17, -0.2f, 0.5f, 0.1f);
        offset_print_depth(6 + 20 * i, 6);
        glDisable(caps[i]);
    }
    /* Unfilled polygons, through the draw module. */
    glPointSize(3);
    for (int i = 0; i < 3; i++) {
        for (int m = 0; m < 2; m++) {
            glPolygonMode(GL_FRONT_AND_BACK, m ? GL_POINT : GL_LINE);
            glEnable(caps[i]);
            glColor3f(0, 1, 0.3f * i);
            float x0 = 3.3f + 20 * i, y0 = 24.6f + 20 * m;
            offset_tri(x0, y0, 15, -0.2f, 0.5f, 0.1f);
            glDisable(caps[i]);
            offset_print_depth((int)x0, (int)y0);
            offset_print_depth((int)x0 + 7, (int)y0);
        }
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    /* Lines and points are never offset. */
    glEnable(GL_POLYGON_OFFSET_LINE);
    glEnable(GL_POLYGON_OFFSET_POINT);
    glColor3f(1, 1, 1);
    glBegin(GL_LINES);
    glVertex3f(0.5f, 62.5f, 0.3f); glVertex3f(40.5f, 62.5f, -0.3f);
    glEnd();
    glBegin(GL_POINTS);
    glVertex3f(50.5f, 62.5f, 0.25f);
    glEnd();
    offset_print_depth(20, 62);
    offset_print_depth(50, 62);
    return case_finish();
}
