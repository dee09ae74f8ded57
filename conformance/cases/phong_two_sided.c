/* clause: GL 2.1 §2.14.1 two-sided lighting per pixel: facing picks the back material and flips the normal */
/* tolerance: phong (within 2 LSB on >= 99.9% of pixels; Mesa reference is the GLSL program in phong.h) */
#include "phong.h"

int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 96);
    phong_view();
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    { float p[4] = {1.5f, 1, 1.5f, 1}; glLightfv(GL_LIGHT0, GL_POSITION, p); }
    { float s[4] = {1, 1, 1, 1}; glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, s); glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40); }
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1); { float b[4] = {0.2f, 0.8f, 0.3f, 1}; glMaterialfv(GL_BACK, GL_DIFFUSE, b); glMaterialf(GL_BACK, GL_SHININESS, 10); }
    phong_on();
    glRotatef(60, 1, 0.3f, 0); glBegin(GL_TRIANGLES); for (int i = 0; i < 6; i++) { float a0 = i * 1.047f, a1 = (i + 1) * 1.047f; glNormal3f(0, 0, 1); glVertex3f(0, 0, 0.3f); glNormal3f(cosf(a0) * 0.5f, sinf(a0) * 0.5f, 0.7f); glVertex3f(1.4f * cosf(a0), 1.4f * sinf(a0), 0); glNormal3f(cosf(a1) * 0.5f, sinf(a1) * 0.5f, 0.7f); glVertex3f(1.4f * cosf(a1), 1.4f * sinf(a1), 0); } glEnd();
    glBegin(GL_TRIANGLES); for (int i = 0; i < 6; i++) { float a0 = i * 1.047f, a1 = (i + 1) * 1.047f; glNormal3f(0, 0, 1); glVertex3f(0, 0, -0.3f); glNormal3f(cosf(a1) * 0.5f, sinf(a1) * 0.5f, 0.7f); glVertex3f(0.9f * cosf(a1), 0.9f * sinf(a1), -0.5f); glNormal3f(cosf(a0) * 0.5f, sinf(a0) * 0.5f, 0.7f); glVertex3f(0.9f * cosf(a0), 0.9f * sinf(a0), -0.5f); } glEnd();
    phong_off();
    return case_finish();
}
