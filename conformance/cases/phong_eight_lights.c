/* clause: GL 2.1 §2.14.1 all eight lights per pixel */
/* tolerance: phong (within 2 LSB on >= 99.9% of pixels; Mesa reference is the GLSL program in phong.h) */
#include "phong.h"

int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 96);
    phong_view();
    glEnable(GL_LIGHTING);
    for (int i = 0; i < 8; i++) { float a = i * 0.785398f; float p[4] = {2 * cosf(a), 2 * sinf(a), 1.5f, (float)(i % 2)}; float c[4] = {0.08f + 0.04f * i, 0.35f - 0.04f * i, 0.1f + 0.02f * i, 1}; glLightfv(GL_LIGHT0 + i, GL_POSITION, p); glLightfv(GL_LIGHT0 + i, GL_DIFFUSE, c); glLightfv(GL_LIGHT0 + i, GL_SPECULAR, c); glLightf(GL_LIGHT0 + i, GL_QUADRATIC_ATTENUATION, 0.05f * i); glEnable(GL_LIGHT0 + i); }
    { float s[4] = {1, 1, 1, 1}; glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, s); glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40); }
    phong_on();
    phong_sphere(1.3f, 16, 12);
    phong_off();
    return case_finish();
}
