/* clause: GL 2.1 §2.7 + table 6.10 current normal defaults to (0,0,1): lit without any glNormal call; mesa-behaviour.md §2 defaults */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    GLfloat n[4];
    glGetFloatv(GL_CURRENT_NORMAL, n);
    lc_print("current normal", n, 3);
    lc_mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 4.0f);
    for (int i = 0; i < 16; i++) {
        float a = (float)(i * M_PI / 24.0);
        lc_light4(GL_LIGHT0, GL_POSITION, sinf(a), 0, cosf(a), 0); /* light swings away from the default normal */
        lc_cell(i % 4, i / 4, 0, 0, -3, 1, 0);
    }
    return case_finish();
}
