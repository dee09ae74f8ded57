/* clause: GL 2.1 §2.11.2 glFrustum and glOrtho matrices (and gluPerspective/gluOrtho2D) queried after the call; GL_INVALID_VALUE for bad planes */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 2, -0.5, 1.5, 1, 11);
    case_print_matrix("frustum", GL_PROJECTION_MATRIX);
    glLoadIdentity();
    glOrtho(-2, 6, -1, 3, -4, 12);
    case_print_matrix("ortho", GL_PROJECTION_MATRIX);
    glLoadIdentity();
    gluPerspective(45, 1.5, 0.5, 50);
    case_print_matrix("gluPerspective", GL_PROJECTION_MATRIX);
    glLoadIdentity();
    gluOrtho2D(0, 64, 0, 64);
    case_print_matrix("gluOrtho2D", GL_PROJECTION_MATRIX);
    glFrustum(-1, 1, -1, 1, 0, 10);
    case_errors("glFrustum near=0");
    glFrustum(-1, -1, -1, 1, 1, 10);
    case_errors("glFrustum left=right");
    glOrtho(0, 1, 2, 2, 0, 1);
    case_errors("glOrtho bottom=top");
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(-1, -1, -2);
    glColor3f(0, 1, 0); glVertex3f(1.5f, -1, -4);
    glColor3f(0, 0, 1); glVertex3f(0, 2, -6);
    glEnd();
    return case_finish();
}
