/* clause: GL_WIN_phong_shading with lighting disabled behaves as smooth shading */
/* tolerance: phong (within 2 LSB on >= 99.9% of pixels; Mesa reference is the GLSL program in phong.h) */
#include "phong.h"

int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 96);
    phong_view();
    
    phong_on();
    glBegin(GL_TRIANGLES); glColor3f(1, 0, 0); glVertex3f(-1.5f, -1.2f, 0); glColor3f(0, 1, 0); glVertex3f(1.5f, -1.2f, 0); glColor3f(0, 0, 1); glVertex3f(0, 1.5f, 0); glEnd();
    phong_off();
    return case_finish();
}
