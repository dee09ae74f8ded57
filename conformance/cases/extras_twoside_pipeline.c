/* clause: GL 2.1 §2.14.1, §3.5.5, §3.5.6 two-sided lighting on polygons that go through the draw module (polygon stipple, GL_LINE mode, polygon offset): the facing the draw module computes selects the back colours; docs/mesa-findings.md "draw pipeline" */
#include "case.h"
static void quad(float x, float y, int cw) {
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0, 1);
    if (!cw) {
        glVertex2f(x + 0.3f, y + 0.4f); glVertex2f(x + 28.6f, y + 1.2f); glVertex2f(x + 14.1f, y + 28.7f);
    } else {
        glVertex2f(x + 0.3f, y + 0.4f); glVertex2f(x + 14.1f, y + 28.7f); glVertex2f(x + 28.6f, y + 1.2f);
    }
    glEnd();
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 64);
    case_window_ortho();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (GLfloat[4]){1, 0.3f, 0.2f, 1});
    glMaterialfv(GL_BACK, GL_DIFFUSE, (GLfloat[4]){0.2f, 0.4f, 1, 1});
    GLubyte pat[128];
    for (int i = 0; i < 128; i++) pat[i] = (i & 4) ? 0xCC : 0x33;
    glPolygonStipple(pat);
    for (int cw = 0; cw < 2; cw++) {
        glEnable(GL_POLYGON_STIPPLE);
        quad(2, 2 + 32 * cw, cw);
        glDisable(GL_POLYGON_STIPPLE);
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1, 1);
        quad(34, 2 + 32 * cw, cw);
        glDisable(GL_POLYGON_OFFSET_FILL);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        quad(66, 2 + 32 * cw, cw);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    }
    return case_finish();
}
