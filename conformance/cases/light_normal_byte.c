/* clause: GL 2.1 §2.7/table 2.9 glNormal3b uses (2c+1)/255: (0,0,127) is exactly +z, a 0 component becomes 1/255; mesa-behaviour.md §3 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    GLfloat n[4];
    glNormal3b(0, 0, 127);
    glGetFloatv(GL_CURRENT_NORMAL, n);
    printf("normal3b(0,0,127): %.6f %.6f %.6f\n", n[0], n[1], n[2]);
    glNormal3b(-128, 64, 0);
    glGetFloatv(GL_CURRENT_NORMAL, n);
    printf("normal3b(-128,64,0): %.6f %.6f %.6f\n", n[0], n[1], n[2]);
    glNormal3s(0, 0, 32767);
    glGetFloatv(GL_CURRENT_NORMAL, n);
    printf("normal3s(0,0,32767): %.6f %.6f %.6f\n", n[0], n[1], n[2]);
    lc_light4(GL_LIGHT0, GL_POSITION, 1, 0, 0, 0); /* grazing light: only the 1/255 x component is lit */
    for (int i = 0; i < 16; i++) {
        GLbyte c = (GLbyte)(i * 8 - 64);
        glNormal3b(c, 0, 100);
        lc_cell(i % 4, i / 4, 0, 0, -3, 1, 0);
    }
    return case_finish();
}
