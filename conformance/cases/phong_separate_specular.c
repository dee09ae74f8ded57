/* clause: GL 2.1 §2.14.1 / §3.9 separate specular colour per pixel */
/* tolerance: phong (within 2 LSB on >= 99.9% of pixels; Mesa reference is the GLSL program in phong.h) */
#include "phong.h"

int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 96);
    phong_view();
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    { float p[4] = {1.5f, 1, 1.5f, 1}; glLightfv(GL_LIGHT0, GL_POSITION, p); }
    { float s[4] = {0.2f, 0.4f, 1, 1}, d[4] = {0.8f, 0.3f, 0.1f, 1}; glMaterialfv(GL_FRONT, GL_SPECULAR, s); glMaterialfv(GL_FRONT, GL_DIFFUSE, d); glMaterialf(GL_FRONT, GL_SHININESS, 20); }
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    phong_on();
    phong_sphere(1.3f, 16, 12);
    phong_off();
    return case_finish();
}
