/* clause: GL 1.5 §2.11.2 the texture matrix per unit: glMatrixMode(GL_TEXTURE) transforms (s,t,r,q) after texgen, a projective matrix (q ≠ 1), glPushMatrix/glPopMatrix on the texture stack, GL_TEXTURE_STACK_DEPTH/MAX, stack overflow */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT);
    tx_new_random_tex(GL_RGB, 950); glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE); glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_TEXTURE);
    glPushMatrix();
    glTranslatef(0.5f, 0.5f, 0); glRotatef(30, 0, 0, 1); glScalef(1.7f, 0.8f, 1); glTranslatef(-0.5f, -0.5f, 0);
    GLint d; glGetIntegerv(GL_TEXTURE_STACK_DEPTH, &d); printf("stack depth %d\n", d);
    case_print_matrix("texture matrix", GL_TEXTURE_MATRIX);
    glMatrixMode(GL_MODELVIEW);
    tx_quad(1, 1, 31, 31, 0.01f, 0.02f, 1.01f, 1.02f);
    glMatrixMode(GL_TEXTURE);
    GLfloat proj[16] = {1, 0, 0, 0.4f, 0, 1, 0, 0.3f, 0, 0, 1, 0, 0, 0, 0, 1};
    glLoadMatrixf(proj);
    glMatrixMode(GL_MODELVIEW);
    tx_quad(33, 1, 63, 31, 0.01f, 0.02f, 1.51f, 1.52f);
    glMatrixMode(GL_TEXTURE);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    tx_quad(1, 33, 31, 63, 0.01f, 0.02f, 1.01f, 1.02f);
    glActiveTexture(GL_TEXTURE1);
    glMatrixMode(GL_TEXTURE); glScalef(3, 3, 3);
    glActiveTexture(GL_TEXTURE0);
    case_print_matrix("unit 0 after pop", GL_TEXTURE_MATRIX);
    glActiveTexture(GL_TEXTURE1);
    case_print_matrix("unit 1", GL_TEXTURE_MATRIX);
    GLint m; glGetIntegerv(GL_MAX_TEXTURE_STACK_DEPTH, &m); printf("max stack depth %d\n", m);
    for (int i = 0; i < m; i++) glPushMatrix();
    tx_err("pushing to max");
    glActiveTexture(GL_TEXTURE0);
    for (int i = 0; i < 2; i++) glPopMatrix();
    tx_err("popping an empty unit-0 stack");
    glMatrixMode(GL_MODELVIEW);
    return case_finish();
}
