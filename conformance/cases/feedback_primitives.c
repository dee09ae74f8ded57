/* clause: GL 2.1 §5.3, §2.6.1 feedback of every glBegin mode: points, lines, strips and loops as LINE and LINE_RESET tokens, triangles, strips, fans, quads, quad strips and polygons as POLYGON tokens of Mesa's decomposition, edge flags, incomplete primitives, glRect; docs/mesa-findings.md "Pixel path" §10 */
#include "pixel.h"
static void verts(int n) { for (int i = 0; i < n; i++) glVertex2f(4 + 6 * (i % 5) + 0.25f * i, 4 + 7 * (i / 5) + (i & 1) * 3); }
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 48);
    px_ortho();
    GLenum modes[] = {GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};
    const char *mn[] = {"POINTS", "LINES", "LINE_STRIP", "LINE_LOOP", "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN", "QUADS", "QUAD_STRIP", "POLYGON"};
    int counts[] = {1, 2, 3, 5, 7};
    for (int m = 0; m < 10; m++) {
        px_feedback(GL_2D);
        for (int c = 0; c < 5; c++) { glBegin(modes[m]); verts(counts[c]); glEnd(); glPassThrough((GLfloat)counts[c]); }
        px_fb_dump(mn[m], glRenderMode(GL_RENDER));
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    px_feedback(GL_2D);
    glBegin(GL_POLYGON); glEdgeFlag(GL_TRUE); glVertex2f(5, 5); glEdgeFlag(GL_FALSE); glVertex2f(30, 5); glEdgeFlag(GL_TRUE); glVertex2f(30, 30); glVertex2f(5, 30); glEnd();
    glEdgeFlag(GL_FALSE); glBegin(GL_TRIANGLES); glVertex2f(40, 5); glVertex2f(60, 5); glVertex2f(50, 20); glEnd(); glEdgeFlag(GL_TRUE);
    glBegin(GL_QUADS); glVertex2f(40, 25); glVertex2f(60, 25); glVertex2f(60, 40); glVertex2f(40, 40); glEnd();
    px_fb_dump("polygon mode LINE with edge flags", glRenderMode(GL_RENDER));
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    px_feedback(GL_2D);
    glBegin(GL_POLYGON); glVertex2f(5, 5); glEdgeFlag(GL_FALSE); glVertex2f(30, 5); glEdgeFlag(GL_TRUE); glVertex2f(30, 30); glVertex2f(5, 30); glEnd();
    px_fb_dump("polygon mode POINT with an edge flag", glRenderMode(GL_RENDER));
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    px_feedback(GL_3D);
    glRectf(2, 3, 10, 12); glRecti(20, 20, 15, 10);
    px_fb_dump("glRect", glRenderMode(GL_RENDER));
    return case_finish();
}
