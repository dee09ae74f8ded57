/* clause: GL 2.1 §2.6.3: only the vertex commands between glBegin and glEnd; Mesa's BeginEnd dispatch table: every other command records GL_INVALID_OPERATION, returns 0/GL_FALSE/NULL and writes no output; docs/mesa-findings.md "Between glBegin and glEnd" */
#include "case.h"
#define T(name, ...) do { glBegin(GL_POINTS); __VA_ARGS__; glEnd(); case_errors(name); } while (0)
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLuint l = 77; GLboolean b = 9; GLint i = 77; const GLubyte *s = (const GLubyte *)"x";
    T("glGenLists", l = glGenLists(2)); printf("  returned %u, glIsList(1) %d\n", l, glIsList(1));
    GLuint base = glGenLists(3);
    T("glDeleteLists", glDeleteLists(base, 3)); printf("  glIsList(base) %d\n", glIsList(base));
    T("glIsList", b = glIsList(base)); printf("  returned %d\n", b);
    T("glNewList", glNewList(50, GL_COMPILE)); glGetIntegerv(GL_LIST_INDEX, &i); printf("  list index %d\n", i);
    T("glEndList", glEndList());
    T("glListBase", glListBase(5)); glGetIntegerv(GL_LIST_BASE, &i); printf("  list base %d\n", i);
    T("glCallList(unknown)", glCallList(999));
    T("glCallList(0)", glCallList(0));
    T("glFlush", glFlush());
    T("glFinish", glFinish());
    T("glGetString", s = glGetString(GL_VENDOR)); printf("  returned NULL %d\n", s == NULL);
    T("glIsEnabled", b = glIsEnabled(GL_DEPTH_TEST)); printf("  returned %d\n", b);
    T("glPixelStorei", glPixelStorei(GL_UNPACK_ALIGNMENT, 2)); glGetIntegerv(GL_UNPACK_ALIGNMENT, &i); printf("  unpack alignment %d\n", i);
    T("glRenderMode", i = glRenderMode(GL_SELECT)); printf("  returned %d\n", i);
    T("glInitNames", glInitNames());
    T("glRectf", glRectf(0, 0, 8, 8));
    T("glEdgeFlag, glMaterialf, glSecondaryColor3f", glEdgeFlag(GL_FALSE); glMaterialf(GL_FRONT, GL_SHININESS, 3); glSecondaryColor3f(1, 0, 0));
    T("glLoadTransposeMatrixf", { GLfloat m[16] = {1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1}; glLoadTransposeMatrixf(m); });
    T("glWindowPos2i", glWindowPos2i(1, 1));
    T("glProvokingVertex", glProvokingVertex(GL_FIRST_VERTEX_CONVENTION));
    GLfloat f[4] = {9, 9, 9, 9};
    T("glGetMaterialfv", glGetMaterialfv(GL_FRONT, GL_DIFFUSE, f)); printf("  output written %d\n", f[0] != 9);
    T("glGetError", i = glGetError()); printf("  returned %d\n", i);
    return case_finish();
}
