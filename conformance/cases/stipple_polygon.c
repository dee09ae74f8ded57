/* clause: GL 2.1 §3.5.6 polygon stipple: window-aligned 32x32 pattern on filled triangles, quads and a depth-tested overlap; points, lines and unfilled polygons unaffected; docs/mesa-findings.md "Polygon stipple" */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 80, 50);
    case_window_ortho();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GLubyte pat[128];
    for (int i = 0; i < 128; i++) pat[i] = (GLubyte)(i * 37 + (i >> 2) * 11) ^ (GLubyte)(0x55 << (i & 1));
    glPolygonStipple(pat);
    glEnable(GL_POLYGON_STIPPLE);
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(2.3f, 2.2f, 0.5f);
    glColor3f(0, 1, 0); glVertex3f(46.6f, 5.1f, -0.5f);
    glColor3f(0, 0, 1); glVertex3f(20.2f, 47.7f, 0);
    glEnd();
    glColor3f(1, 1, 1);
    glBegin(GL_QUADS);
    glVertex3f(30.2f, 10.3f, 0.1f); glVertex3f(77.5f, 11.2f, 0.1f); glVertex3f(76.2f, 40.4f, 0.1f); glVertex3f(31.1f, 39.6f, 0.1f);
    glEnd();
    glColor3f(1, 1, 0);
    glBegin(GL_LINES);
    glVertex2f(1.5f, 48.5f); glVertex2f(78.5f, 46.5f);
    glEnd();
    glPointSize(4);
    glBegin(GL_POINTS);
    glVertex2f(60.5f, 4.5f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(0, 1, 1);
    glRectf(50.3f, 2.2f, 70.6f, 8.4f);
    GLubyte back[128];
    memset(back, 0xEE, sizeof back);
    glGetPolygonStipple(back);
    int same = memcmp(back, pat, 128) == 0;
    printf("round trip %d enabled %d\n", same, glIsEnabled(GL_POLYGON_STIPPLE));
    return case_finish();
}
