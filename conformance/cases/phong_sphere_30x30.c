/* clause: GL_WIN_phong_shading per-pixel lighting, 30x30 sphere; GL 2.1 §2.14.1 */
/* tolerance: phong (within 2 LSB on >= 99.9% of pixels; Mesa reference is the GLSL program in phong.h) */
#include "phong.h"

int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 96);
    phong_view();
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    { float p[4] = {1, 1, 2, 0}; glLightfv(GL_LIGHT0, GL_POSITION, p); }
    { float s[4] = {1, 1, 1, 1}; glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, s); glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40); }
    phong_on();
    phong_sphere(1.3f, 30, 30);
    phong_off();
    return case_finish();
}
