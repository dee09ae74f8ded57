/* clause: GL 2.1 §4.1.8, §4.1.10, §6.2 blend and logic-op state: errors of glBlendEquation[Separate], glBlendFuncSeparate, glLogicOp (invalid enums, inside glBegin), glPushAttrib(GL_COLOR_BUFFER_BIT) round trip, display lists */
#include "case.h"
static void show(const char *what) {
    GLint v[8];
    glGetIntegerv(GL_BLEND_SRC_RGB, &v[0]);
    glGetIntegerv(GL_BLEND_DST_RGB, &v[1]);
    glGetIntegerv(GL_BLEND_SRC_ALPHA, &v[2]);
    glGetIntegerv(GL_BLEND_DST_ALPHA, &v[3]);
    glGetIntegerv(GL_BLEND_EQUATION_RGB, &v[4]);
    glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &v[5]);
    glGetIntegerv(GL_LOGIC_OP_MODE, &v[6]);
    v[7] = glIsEnabled(GL_COLOR_LOGIC_OP);
    GLfloat c[4];
    glGetFloatv(GL_BLEND_COLOR, c);
    printf("%s: %04x %04x %04x %04x eq %04x %04x logic %04x %d color %g %g %g %g\n", what, v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], c[0], c[1], c[2], c[3]);
    case_errors(what);
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    show("defaults");
    glBlendEquation(GL_ONE);
    show("glBlendEquation(GL_ONE)");
    glBlendEquationSeparate(GL_MIN, GL_LOGIC_OP);
    show("glBlendEquationSeparate(GL_MIN, GL_LOGIC_OP)");
    glBlendEquationSeparate(GL_MIN, GL_FUNC_SUBTRACT);
    show("glBlendEquationSeparate(GL_MIN, GL_FUNC_SUBTRACT)");
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_DST_ALPHA, GL_CONSTANT_ALPHA, GL_SRC_ALPHA_SATURATE);
    show("glBlendFuncSeparate ok");
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_DST_ALPHA, GL_CONSTANT_ALPHA, GL_BLEND);
    show("glBlendFuncSeparate(.., GL_BLEND)");
    glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE);
    show("glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE)");
    glBlendColor(0.25f, -1, 3, 0.5f);
    glLogicOp(GL_NAND);
    glEnable(GL_COLOR_LOGIC_OP);
    show("set");
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glBlendEquation(GL_MAX);
    glBlendFunc(GL_ZERO, GL_ONE);
    glBlendColor(0, 0, 0, 0);
    glLogicOp(GL_COPY);
    glDisable(GL_COLOR_LOGIC_OP);
    show("changed");
    glPopAttrib();
    show("popped");
    glBegin(GL_POINTS);
    glBlendEquation(GL_FUNC_ADD);
    glEnd();
    show("glBlendEquation in glBegin");
    glBegin(GL_POINTS);
    glBlendColor(1, 1, 1, 1);
    glEnd();
    show("glBlendColor in glBegin");
    glBegin(GL_POINTS);
    glLogicOp(GL_AND);
    glEnd();
    show("glLogicOp in glBegin");
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
    glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_ZERO);
    glBlendColor(0.5f, 0.5f, 0.5f, 0.5f);
    glLogicOp(GL_OR);
    glEndList();
    show("compiled");
    glCallList(l);
    show("called");
    return case_finish();
}
