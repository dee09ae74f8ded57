/* clause: GL 2.1 §5.4 glCallList, glNewList errors; Mesa dlist.c: _mesa_CallList(0) is GL_INVALID_VALUE, a compiled glCallList(0) does nothing, save_NewList is GL_INVALID_OPERATION whatever its arguments; docs/mesa-findings.md "Display lists" */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    glCallList(0); case_errors("glCallList(0)");
    glNewList(6, GL_COMPILE); glCallList(0); glEndList(); case_errors("compile glCallList(0)");
    glCallList(6); case_errors("call a list holding glCallList(0)");
    glNewList(7, GL_COMPILE_AND_EXECUTE); glCallList(0); glEndList(); case_errors("compile-and-execute glCallList(0)");
    glCallList(7); case_errors("call list 7");
    GLuint zero = 0; glCallLists(1, GL_UNSIGNED_INT, &zero); case_errors("glCallLists of name 0");
    glCallList(12345); case_errors("glCallList of an unknown list");
    glNewList(0, GL_COMPILE); case_errors("glNewList(0, GL_COMPILE)");
    glNewList(8, 0x1234); case_errors("glNewList(8, bad mode)");
    glNewList(0, 0x1234); case_errors("glNewList(0, bad mode)");
    glNewList(8, GL_COMPILE);
    glNewList(0, 0x1234); case_errors("glNewList(0, bad) while compiling");
    glNewList(9, GL_COMPILE); case_errors("glNewList(9) while compiling");
    GLint li; glGetIntegerv(GL_LIST_INDEX, &li); printf("list index %d\n", li);
    glEndList(); case_errors("glEndList");
    printf("glIsList(8) %d glIsList(9) %d\n", glIsList(8), glIsList(9));
    glEndList(); case_errors("glEndList without a list");
    glBegin(GL_POINTS); glNewList(0, 0x1234); glEnd(); case_errors("glNewList(0, bad) inside glBegin/glEnd");
    glCallLists(-1, 0x1234, &zero); case_errors("glCallLists(-1, bad type)");
    glCallLists(-1, GL_UNSIGNED_INT, &zero); case_errors("glCallLists(-1, GL_UNSIGNED_INT)");
    glCallLists(1, GL_DOUBLE, &zero); case_errors("glCallLists(1, GL_DOUBLE)");
    glCallLists(1, GL_UNSIGNED_INT, NULL); case_errors("glCallLists(1, GL_UNSIGNED_INT, NULL)");
    return case_finish();
}
