/* clause: GL 2.1 §3.4.2, §3.5.6, §6.1 stipple state: glLineStipple in display lists and glPushAttrib(GL_LINE_BIT), glPolygonStipple with glPushAttrib(GL_POLYGON_STIPPLE_BIT), queries, glLineStipple/glPolygonStipple inside glBegin */
#include "case.h"
static void show(const char *what) {
    GLint p, r;
    glGetIntegerv(GL_LINE_STIPPLE_PATTERN, &p);
    glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &r);
    GLubyte s[128];
    glGetPolygonStipple(s);
    printf("%s: pattern 0x%04x repeat %d line %d poly %d stipple %02x %02x %02x\n", what, p, r, glIsEnabled(GL_LINE_STIPPLE), glIsEnabled(GL_POLYGON_STIPPLE), s[0], s[5], s[127]);
    case_errors(what);
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    case_window_ortho();
    glClear(GL_COLOR_BUFFER_BIT);
    show("defaults");
    GLubyte a[128], b[128];
    for (int i = 0; i < 128; i++) { a[i] = (GLubyte)(i * 3); b[i] = (GLubyte)~i; }
    glPolygonStipple(a);
    glLineStipple(3, 0xA5A5);
    glEnable(GL_LINE_STIPPLE);
    show("set");
    glPushAttrib(GL_LINE_BIT | GL_POLYGON_STIPPLE_BIT);
    glLineStipple(-4, 0x1234);
    glDisable(GL_LINE_STIPPLE);
    glPolygonStipple(b);
    show("changed");
    glPopAttrib();
    show("popped");
    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_POLYGON_STIPPLE);
    glDisable(GL_LINE_STIPPLE);
    show("enables changed");
    glPopAttrib();
    show("enables popped");
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glLineStipple(1000, 0x00FF);
    glEnable(GL_POLYGON_STIPPLE);
    glEndList();
    show("compiled");
    glCallList(l);
    show("called");
    glBegin(GL_LINES);
    glLineStipple(2, 0x0F0F);
    glEnd();
    show("glLineStipple in glBegin");
    glBegin(GL_LINES);
    glPolygonStipple(b);
    glEnd();
    show("glPolygonStipple in glBegin");
    glColor3f(1, 1, 1);
    glRectf(1, 1, 31, 16);
    glBegin(GL_LINES);
    glVertex2f(0.5f, 20.5f); glVertex2f(31.5f, 24.5f);
    glEnd();
    return case_finish();
}
