/* clause: GL 2.1 §2.14.1 GL_SPOT_DIRECTION is multiplied by the upper 3×3 of the modelview and stored unnormalized: S(2) gives (0,0,-2), RotY(90) gives (-1,0,0), translation is ignored; mesa-behaviour.md §2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLfloat v[4];
    GLint iv[4];
    (void)v;
    (void)iv;
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glScalef(2, 2, 2);
    lc_light4(GL_LIGHT1, GL_SPOT_DIRECTION, 0, 0, -1, 0); glGetLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, v); lc_print("S(2)", v, 3);
    glLoadIdentity();
    glRotatef(90, 0, 1, 0);
    lc_light4(GL_LIGHT2, GL_SPOT_DIRECTION, 0, 0, -1, 0); glGetLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, v); lc_print("RotY(90)", v, 3);
    glLoadIdentity();
    glTranslatef(4, 5, 6);
    lc_light4(GL_LIGHT3, GL_SPOT_DIRECTION, 1, 2, 3, 0); glGetLightfv(GL_LIGHT3, GL_SPOT_DIRECTION, v); lc_print("T(4,5,6)", v, 3);
    glLoadIdentity();
    glScalef(1, 3, 0.5f);
    glRotatef(45, 1, 0, 0);
    lc_light4(GL_LIGHT4, GL_SPOT_DIRECTION, 0, 1, -1, 0); glGetLightfv(GL_LIGHT4, GL_SPOT_DIRECTION, v); lc_print("S(1,3,0.5)·RotX(45)", v, 3);
    glLoadIdentity();
    lc_light4(GL_LIGHT5, GL_SPOT_DIRECTION, 0, 0, -7, 0); glGetLightfv(GL_LIGHT5, GL_SPOT_DIRECTION, v); lc_print("(0,0,-7) kept unnormalized", v, 3);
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
