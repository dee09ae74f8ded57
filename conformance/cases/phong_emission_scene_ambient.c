/* clause: GL 2.1 §2.14.1 emission and scene ambient per pixel */
/* tolerance: phong (within 2 LSB on >= 99.9% of pixels; Mesa reference is the GLSL program in phong.h) */
#include "phong.h"

int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 96);
    phong_view();
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    { float p[4] = {1, 1, 2, 0}; glLightfv(GL_LIGHT0, GL_POSITION, p); }
    { float e[4] = {0.1f, 0, 0.2f, 1}, a[4] = {0.3f, 0.4f, 0.2f, 1}, m[4] = {0.5f, 0.5f, 0.9f, 1}; glMaterialfv(GL_FRONT, GL_EMISSION, e); glLightModelfv(GL_LIGHT_MODEL_AMBIENT, a); glMaterialfv(GL_FRONT, GL_AMBIENT, m); }
    phong_on();
    phong_sphere(1.3f, 16, 12);
    phong_off();
    return case_finish();
}
