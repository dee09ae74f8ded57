/* clause: GL 2.1 §5.4 glCallLists, glListBase; Mesa dlist.c save_CallLists records the names and applies the list base when the list runs; name types; docs/mesa-findings.md "Display lists" */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    GLfloat m[16];
    glMatrixMode(GL_MODELVIEW);
    glNewList(10, GL_COMPILE); glTranslatef(1, 0, 0); glEndList();
    glNewList(11, GL_COMPILE); glTranslatef(0, 1, 0); glEndList();
    glNewList(12, GL_COMPILE); glTranslatef(0, 0, 1); glEndList();
    GLubyte ub[2] = {0, 1};
    glListBase(10);
    glNewList(30, GL_COMPILE); glCallLists(2, GL_UNSIGNED_BYTE, ub); glEndList();
    glListBase(11);
    glLoadIdentity(); glCallList(30);
    glGetFloatv(GL_MODELVIEW_MATRIX, m); printf("compiled with base 10, run with base 11: %g %g %g\n", m[12], m[13], m[14]);
    ub[1] = 0;
    glLoadIdentity(); glCallList(30);
    glGetFloatv(GL_MODELVIEW_MATRIX, m); printf("names changed after compiling: %g %g %g\n", m[12], m[13], m[14]);
    glListBase(0);
    GLbyte sb[2] = {-1, 11};
    glListBase(11); glLoadIdentity(); glCallLists(2, GL_BYTE, sb);
    glGetFloatv(GL_MODELVIEW_MATRIX, m); printf("GL_BYTE {-1, 11} base 11: %g %g %g\n", m[12], m[13], m[14]);
    GLubyte b2[4] = {0, 10, 0, 12}, b3[3] = {0, 0, 11}, b4[4] = {0, 0, 0, 12};
    glListBase(0);
    glLoadIdentity(); glCallLists(2, GL_2_BYTES, b2); glCallLists(1, GL_3_BYTES, b3); glCallLists(1, GL_4_BYTES, b4);
    glGetFloatv(GL_MODELVIEW_MATRIX, m); printf("2/3/4_BYTES: %g %g %g\n", m[12], m[13], m[14]);
    GLfloat fl[2] = {10.9f, 12.2f}; GLushort us[1] = {11}; GLshort ss[1] = {12}; GLint si[1] = {10};
    glLoadIdentity(); glCallLists(2, GL_FLOAT, fl); glCallLists(1, GL_UNSIGNED_SHORT, us); glCallLists(1, GL_SHORT, ss); glCallLists(1, GL_INT, si);
    glGetFloatv(GL_MODELVIEW_MATRIX, m); printf("FLOAT/USHORT/SHORT/INT: %g %g %g\n", m[12], m[13], m[14]);
    case_errors("end");
    return case_finish();
}
