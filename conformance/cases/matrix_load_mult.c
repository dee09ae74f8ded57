/* clause: GL 2.1 §2.11.2 glLoadMatrix/glMultMatrix (column-major), glLoadTransposeMatrix/glMultTransposeMatrix, glLoadIdentity; queried with glGetFloatv/glGetDoublev */
#include "case.h"
int main(int argc, char **argv) {
    static const GLfloat m[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
    static const GLdouble shear[16] = {1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 0.1, -0.2, 0, 1};
    case_begin(argc, argv, 64, 64);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(m);
    case_print_matrix("load", GL_MODELVIEW_MATRIX);
    glMultMatrixf(m);
    case_print_matrix("load*mult", GL_MODELVIEW_MATRIX);
    glLoadTransposeMatrixf(m);
    case_print_matrix("load transpose", GL_MODELVIEW_MATRIX);
    GLfloat t[16];
    glGetFloatv(GL_TRANSPOSE_MODELVIEW_MATRIX, t);
    case_print4f("GL_TRANSPOSE_MODELVIEW_MATRIX row0", t);
    glLoadIdentity();
    glMultMatrixd(shear);
    GLdouble dm[16];
    glGetDoublev(GL_MODELVIEW_MATRIX, dm);
    printf("double: %.9g %.9g %.9g %.9g\n", dm[4], dm[12], dm[13], dm[15]);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(-0.8f, -0.8f);
    glColor3f(0, 1, 0); glVertex2f(0.6f, -0.7f);
    glColor3f(0, 0, 1); glVertex2f(-0.3f, 0.7f);
    glEnd();
    return case_finish();
}
