/* clause: GL 2.1 §2.14.1 GL_POSITION is multiplied by the modelview at glLight time and stored without dividing by w: under T(1,2,3)·S(2): (1,1,1,1)→(3,4,5,1), (1,0,0,2)→(4,4,6,2), (0,0,2,0)→(0,0,4,0); mesa-behaviour.md §2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLfloat v[4];
    GLint iv[4];
    (void)v;
    (void)iv;
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(1, 2, 3);
    glScalef(2, 2, 2);
    lc_light4(GL_LIGHT1, GL_POSITION, 1, 1, 1, 1); glGetLightfv(GL_LIGHT1, GL_POSITION, v); lc_print("(1,1,1,1)", v, 4);
    lc_light4(GL_LIGHT2, GL_POSITION, 1, 0, 0, 2); glGetLightfv(GL_LIGHT2, GL_POSITION, v); lc_print("(1,0,0,2)", v, 4);
    lc_light4(GL_LIGHT3, GL_POSITION, 0, 0, 2, 0); glGetLightfv(GL_LIGHT3, GL_POSITION, v); lc_print("(0,0,2,0)", v, 4);
    glLoadIdentity();
    glGetLightfv(GL_LIGHT1, GL_POSITION, v); lc_print("(1,1,1,1) after glLoadIdentity", v, 4);
    glRotatef(90, 0, 0, 1);
    glTranslatef(0, 0, -5);
    lc_light4(GL_LIGHT4, GL_POSITION, 1, 2, 3, 1); glGetLightfv(GL_LIGHT4, GL_POSITION, v); lc_print("RotZ(90)·T(0,0,-5): (1,2,3,1)", v, 4);
    lc_light4(GL_LIGHT5, GL_POSITION, 1, 2, 3, 0); glGetLightfv(GL_LIGHT5, GL_POSITION, v); lc_print("RotZ(90)·T(0,0,-5): (1,2,3,0)", v, 4);
    glLoadIdentity();
    GLfloat m[16] = {1, 0, 0, 0.5f, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; /* a projective modelview: row 4 = (0.5,0,0,1) */
    glLoadMatrixf(m);
    lc_light4(GL_LIGHT6, GL_POSITION, 2, 1, 1, 1); glGetLightfv(GL_LIGHT6, GL_POSITION, v); lc_print("projective MV: (2,1,1,1)", v, 4);
    glLoadIdentity();
    case_errors("queries");
    /* a lit cell with whatever state the queries left */
    lc_grid(1, 1, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_prepare_identity();
    glLoadIdentity();
    lc_cell(0, 0, 0, 0, -3, 1, 0);
    return case_finish();
}
