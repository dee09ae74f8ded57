/* clause: GL 2.1 §2.11.2 matrix stacks: glPushMatrix/glPopMatrix per mode, stack depths; mesa-behaviour.md §2 errors */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    GLint d;
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0.5f, 0, 0);
    glPushMatrix();
    glRotatef(90, 0, 0, 1);
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &d);
    printf("modelview depth after push: %d\n", d);
    case_print_matrix("pushed+rotated", GL_MODELVIEW_MATRIX);
    glColor3f(1, 0, 0);
    glRectf(-0.2f, -0.2f, 0.3f, 0.1f);
    glPopMatrix();
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &d);
    printf("modelview depth after pop: %d\n", d);
    case_print_matrix("popped", GL_MODELVIEW_MATRIX);
    glColor3f(0, 1, 0);
    glRectf(-0.2f, -0.2f, 0.3f, 0.1f);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glScalef(0.5f, 0.5f, 1);
    glGetIntegerv(GL_PROJECTION_STACK_DEPTH, &d);
    printf("projection depth: %d\n", d);
    glMatrixMode(GL_MODELVIEW);
    glColor3f(0, 0, 1);
    glRectf(-0.2f, -0.2f, 0.3f, 0.1f);
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    GLint maxmv, maxp, maxt;
    glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &maxmv);
    glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH, &maxp);
    glGetIntegerv(GL_MAX_TEXTURE_STACK_DEPTH, &maxt);
    printf("max depths modelview %d projection %d texture %d\n", maxmv, maxp, maxt);
    return case_finish();
}
