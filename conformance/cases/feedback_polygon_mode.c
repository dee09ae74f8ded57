/* clause: GL 2.1 §5.3, §3.5 feedback with culling (front/back, CW/CCW), two-sided lighting (back colours), polygon modes LINE and POINT per face (LINE_RESET starts each polygon, Mesa's sticky reset flag), wide lines and large points (no effect on feedback); docs/mesa-findings.md "Pixel path" §10 */
#include "pixel.h"
static void tris(void) {
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(4, 4); glVertex2f(20, 4); glVertex2f(12, 16);     /* CCW */
    glColor3f(0, 1, 0); glVertex2f(30, 4); glVertex2f(38, 16); glVertex2f(46, 4);    /* CW */
    glEnd();
    glBegin(GL_QUADS); glColor3f(0, 0, 1); glVertex2f(4, 20); glVertex2f(20, 20); glVertex2f(20, 36); glVertex2f(4, 36); glEnd();
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 48);
    px_ortho();
    GLenum cull[] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
    for (int c = 0; c < 3; c++) for (int f = 0; f < 2; f++) {
        glEnable(GL_CULL_FACE); glCullFace(cull[c]); glFrontFace(f ? GL_CW : GL_CCW);
        px_feedback(GL_2D); tris();
        char b[64]; snprintf(b, sizeof b, "cull %s front %s", c == 0 ? "FRONT" : c == 1 ? "BACK" : "FRONT_AND_BACK", f ? "CW" : "CCW");
        px_fb_dump(b, glRenderMode(GL_RENDER));
    }
    glDisable(GL_CULL_FACE); glFrontFace(GL_CCW);
    glPolygonMode(GL_FRONT, GL_LINE); glPolygonMode(GL_BACK, GL_POINT);
    px_feedback(GL_2D); tris(); px_fb_dump("front LINE back POINT", glRenderMode(GL_RENDER));
    glPolygonMode(GL_FRONT, GL_POINT); glPolygonMode(GL_BACK, GL_LINE);
    px_feedback(GL_2D); tris();
    glBegin(GL_LINES); glVertex2f(50, 30); glVertex2f(60, 40); glEnd();
    tris();
    px_fb_dump("front POINT back LINE, a line between", glRenderMode(GL_RENDER));
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glEnable(GL_LIGHTING); glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1); glEnable(GL_LIGHT0);
    GLfloat fd[4] = {1, 0, 0, 1}, bd[4] = {0, 0, 1, 1};
    glMaterialfv(GL_FRONT, GL_DIFFUSE, fd); glMaterialfv(GL_BACK, GL_DIFFUSE, bd);
    glNormal3f(0, 0, 1);
    px_feedback(GL_3D_COLOR); tris(); px_fb_dump("two-sided lighting", glRenderMode(GL_RENDER));
    glDisable(GL_LIGHTING);
    glLineWidth(5); glPointSize(9); glEnable(GL_LINE_SMOOTH);
    px_feedback(GL_2D); glBegin(GL_LINES); glVertex2f(1, 1); glVertex2f(9, 3); glEnd(); glBegin(GL_POINTS); glVertex2f(7, 7); glEnd();
    px_fb_dump("wide line, large point", glRenderMode(GL_RENDER));
    return case_finish();
}
