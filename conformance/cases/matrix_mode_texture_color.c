/* clause: GL 2.1 §2.11.2 glMatrixMode selects the stack; GL_INVALID_ENUM for a bad mode; texture matrix stack queries */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLint mode, d;
    glGetIntegerv(GL_MATRIX_MODE, &mode);
    printf("default GL_MATRIX_MODE 0x%04x\n", mode);
    glMatrixMode(GL_TEXTURE);
    glTranslatef(0.25f, 0.5f, 0);
    glPushMatrix();
    glGetIntegerv(GL_TEXTURE_STACK_DEPTH, &d);
    printf("texture depth %d\n", d);
    case_print_matrix("texture", GL_TEXTURE_MATRIX);
    glPopMatrix();
    glMatrixMode(GL_LIGHT0);
    case_errors("glMatrixMode(GL_LIGHT0)");
    glGetIntegerv(GL_MATRIX_MODE, &mode);
    printf("GL_MATRIX_MODE 0x%04x\n", mode);
    case_print_matrix("modelview untouched", GL_MODELVIEW_MATRIX);
    return case_finish();
}
