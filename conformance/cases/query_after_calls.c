/* clause: GL 2.1 §6.1.2 data conversions in glGet: current colour/normal, depth range and viewport read as float, int, double and boolean after state calls */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    glColor4f(0.5f, 0.25f, 1.0f, 0.75f);
    glNormal3f(0.3f, -2.0f, 0.0f);
    glDepthRange(0.2, 0.9);
    glViewport(1, 2, 30, 28);
    glClearColor(0.1f, 0.9f, -0.5f, 1.5f);
    GLfloat f[4];
    GLint i[4];
    GLdouble d[4];
    GLboolean b[4];
    glGetFloatv(GL_CURRENT_COLOR, f); case_print4f("color float", f);
    glGetIntegerv(GL_CURRENT_COLOR, i); case_print4i("color int", i);
    glGetDoublev(GL_CURRENT_COLOR, d); printf("color double: %.9g %.9g %.9g %.9g\n", d[0], d[1], d[2], d[3]);
    glGetBooleanv(GL_CURRENT_COLOR, b); printf("color bool: %d %d %d %d\n", b[0], b[1], b[2], b[3]);
    glGetFloatv(GL_CURRENT_NORMAL, f); printf("normal float: %g %g %g\n", f[0], f[1], f[2]);
    glGetIntegerv(GL_CURRENT_NORMAL, i); printf("normal int: %d %d %d\n", i[0], i[1], i[2]);
    glGetIntegerv(GL_DEPTH_RANGE, i); printf("depth range int: %d %d\n", i[0], i[1]);
    glGetDoublev(GL_DEPTH_RANGE, d); printf("depth range double: %.9g %.9g\n", d[0], d[1]);
    glGetFloatv(GL_VIEWPORT, f); case_print4f("viewport float", f);
    glGetBooleanv(GL_VIEWPORT, b); printf("viewport bool: %d %d %d %d\n", b[0], b[1], b[2], b[3]);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, f); case_print4f("clear colour (clamped on store?)", f);
    glGetIntegerv(GL_COLOR_CLEAR_VALUE, i); case_print4i("clear colour int", i);
    glShadeModel(GL_FLAT);
    glGetIntegerv(GL_SHADE_MODEL, i); printf("GL_SHADE_MODEL: 0x%04x\n", i[0]);
    glLineWidth(3.5f);
    glGetIntegerv(GL_LINE_WIDTH, i); printf("GL_LINE_WIDTH int: %d\n", i[0]);
    glBegin(GL_POINTS); glColor3ub(10, 20, 30); glEnd();
    glGetFloatv(GL_CURRENT_COLOR, f); case_print4f("colour set inside Begin/End", f);
    return case_finish();
}
