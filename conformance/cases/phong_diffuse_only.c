/* clause: GL 2.1 §2.14.1 diffuse term per pixel (no specular) */
/* tolerance: phong (within 2 LSB on >= 99.9% of pixels; Mesa reference is the GLSL program in phong.h) */
#include "phong.h"

int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 96);
    phong_view();
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    { float p[4] = {1, 1, 2, 0}; glLightfv(GL_LIGHT0, GL_POSITION, p); }
    phong_on();
    phong_sphere(1.3f, 16, 12);
    phong_off();
    return case_finish();
}
