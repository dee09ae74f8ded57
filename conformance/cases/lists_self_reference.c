/* clause: GL 2.1 §5.4 GL_MAX_LIST_NESTING; Mesa dlist.c execute_list: at most 64 lists deep (the outermost included), deeper calls are skipped without an error; self- and mutually referencing lists; docs/mesa-findings.md "Display lists" */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    GLint nest; glGetIntegerv(GL_MAX_LIST_NESTING, &nest); printf("GL_MAX_LIST_NESTING %d\n", nest);
    GLfloat m[16];
    glMatrixMode(GL_MODELVIEW);
    glNewList(1, GL_COMPILE); glTranslatef(1, 0, 0); glCallList(1); glEndList();
    glLoadIdentity(); glCallList(1);
    glGetFloatv(GL_MODELVIEW_MATRIX, m); printf("list calling itself: %g translations\n", m[12]);
    GLuint two = 2;
    glNewList(2, GL_COMPILE); glTranslatef(1, 0, 0); glCallLists(1, GL_UNSIGNED_INT, &two); glEndList();
    glLoadIdentity(); glCallList(2);
    glGetFloatv(GL_MODELVIEW_MATRIX, m); printf("through glCallLists: %g translations\n", m[12]);
    glNewList(3, GL_COMPILE); glTranslatef(1, 0, 0); glCallList(4); glEndList();
    glNewList(4, GL_COMPILE); glTranslatef(0, 1, 0); glCallList(3); glEndList();
    glLoadIdentity(); glCallList(3);
    glGetFloatv(GL_MODELVIEW_MATRIX, m); printf("3 <-> 4: x %g y %g\n", m[12], m[13]);
    for (int d = 0; d <= 70; d++) {
        glNewList(200 + d, GL_COMPILE);
        if (d == 0) glTranslatef(1, 0, 0); else { glTranslatef(0, 1, 0); glCallList(200 + d - 1); }
        glEndList();
    }
    for (int d = 60; d <= 70; d += 2) {
        glLoadIdentity(); glCallList(200 + d);
        glGetFloatv(GL_MODELVIEW_MATRIX, m); printf("chain %d deep: x %g y %g\n", d, m[12], m[13]);
    }
    /* a binary chain: 2^16 translations */
    for (int d = 1; d <= 16; d++) {
        glNewList(400 + d, GL_COMPILE);
        if (d == 1) { glTranslatef(1, 0, 0); glTranslatef(1, 0, 0); } else { glCallList(400 + d - 1); glCallList(400 + d - 1); }
        glEndList();
    }
    glLoadIdentity(); glCallList(416);
    glGetFloatv(GL_MODELVIEW_MATRIX, m); printf("binary chain of 16: %g translations\n", m[12]);
    /* glCallLists at the top level and the list base */
    GLuint names[3] = {0, 1, 2};
    glListBase(200); glLoadIdentity(); glCallLists(3, GL_UNSIGNED_INT, names);
    glGetFloatv(GL_MODELVIEW_MATRIX, m); printf("glCallLists(200 + {0,1,2}): x %g y %g\n", m[12], m[13]);
    return case_finish();
}
