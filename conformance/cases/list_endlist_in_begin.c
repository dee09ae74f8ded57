/* clause: GL 2.1 §5.4 display lists: glEndList between glBegin and glEnd of a GL_COMPILE_AND_EXECUTE list raises GL_INVALID_OPERATION and still ends the list (Mesa's _mesa_EndList); a later self-referencing glCallLists is then executed, not compiled (found by fuzz/, seed 103153) */
#include "case.h"
static void state(const char *what) {
    GLint index = -1;
    case_errors(what);
    glGetIntegerv(GL_LIST_INDEX, &index);
    printf("%s: GL_LIST_INDEX %d glIsList(1) %d glIsList(3) %d\n", what, index, glIsList(1), glIsList(3));
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    case_window_ortho();
    glNewList(1, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(2, 2);
    glVertex2f(30, 4);
    glEndList();
    glVertex2f(10, 28);
    glEnd();
    state("glEndList inside a GL_COMPILE_AND_EXECUTE glBegin");
    glBegin(GL_TRIANGLES);
    glEndList();
    glEnd();
    state("glEndList inside glBegin without a list");
    glNewList(3, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_LINE_STRIP);
    glEndList();
    static const GLubyte self[] = {3, 3};
    glCallLists(2, GL_UNSIGNED_BYTE, self);
    glEnd();
    state("list 3 ended, then glCallLists(3, 3)");
    glEndList();
    state("glEndList without a list");
    glColor3f(0, 1, 0);
    glCallList(3);
    glVertex2f(1, 30);
    glVertex2f(30, 30);
    glEnd();
    state("glCallList(3) of a list holding glBegin");
    return case_finish();
}
