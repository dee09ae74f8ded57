/* clause: GL 2.1 §2.11.2 glRotate (axis normalized), glTranslate, glScale compose by post-multiplication; queried with glGetFloatv */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glMatrixMode(GL_MODELVIEW);
    glRotatef(30, 0, 0, 1);
    case_print_matrix("rotate 30 z", GL_MODELVIEW_MATRIX);
    glLoadIdentity();
    glRotatef(120, 1, 1, 1);
    case_print_matrix("rotate 120 (1,1,1)", GL_MODELVIEW_MATRIX);
    glLoadIdentity();
    glRotatef(45, 0, 3, 0);
    case_print_matrix("rotate 45 (0,3,0)", GL_MODELVIEW_MATRIX);
    glLoadIdentity();
    glTranslatef(1, 2, 3);
    glScalef(2, 3, 4);
    glRotated(90, 1, 0, 0);
    case_print_matrix("T S R", GL_MODELVIEW_MATRIX);
    glLoadIdentity();
    glRotatef(0, 0, 0, 0);
    case_print_matrix("rotate about zero axis", GL_MODELVIEW_MATRIX);
    glLoadIdentity();
    for (int i = 0; i < 6; i++) {
        glPushMatrix();
        glRotatef(60.0f * i + 7, 0, 0, 1);
        glTranslatef(0.45f, 0, 0);
        glScalef(0.35f, 0.15f, 1);
        glColor3f(i & 1, (i >> 1) & 1, i >= 4 ? 1 : 0.5f);
        glRectf(-1, -1, 1, 1);
        glPopMatrix();
    }
    return case_finish();
}
