/* clause: GL 2.1 §2.6.1 quads, quad strip and fan under per-pixel lighting */
/* tolerance: phong (within 2 LSB on >= 99.9% of pixels; Mesa reference is the GLSL program in phong.h) */
#include "phong.h"

int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 96);
    phong_view();
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    { float p[4] = {1.5f, 1, 1.5f, 1}; glLightfv(GL_LIGHT0, GL_POSITION, p); }
    { float s[4] = {1, 1, 1, 1}; glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, s); glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40); }
    phong_on();
    glBegin(GL_QUADS); glNormal3f(-0.3f, 0, 1); glVertex3f(-1.8f, 0.2f, 0); glNormal3f(0.3f, 0, 1); glVertex3f(-0.2f, 0.2f, 0); glNormal3f(0.3f, 0.3f, 1); glVertex3f(-0.2f, 1.8f, 0); glNormal3f(-0.3f, 0.3f, 1); glVertex3f(-1.8f, 1.8f, 0); glEnd();
    glBegin(GL_QUAD_STRIP); for (int i = 0; i <= 4; i++) { float x = 0.2f + 0.4f * i; glNormal3f(x - 1, 0.2f, 1); glVertex3f(x, 0.2f, 0); glNormal3f(x - 1, -0.2f, 1); glVertex3f(x, 1.8f, 0); } glEnd();
    glBegin(GL_TRIANGLE_FAN); glNormal3f(0, 0, 1); glVertex3f(0, -1, 0.2f); for (int i = 0; i <= 6; i++) { float a = i * 0.5236f + 3.1416f; glNormal3f(cosf(a) * 0.4f, sinf(a) * 0.4f, 0.9f); glVertex3f(1.6f * cosf(a) * 0.6f, -1 + 0.8f * sinf(a) * -1, 0); } glEnd();
    phong_off();
    return case_finish();
}
