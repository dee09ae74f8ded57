/* clause: GL_WIN_phong_shading lights points and lines at their vertices (reference: fixed-function smooth) */
/* tolerance: phong (within 2 LSB on >= 99.9% of pixels; Mesa reference is the GLSL program in phong.h) */
#include "phong.h"

int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 96);
    phong_view();
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    { float p[4] = {1.5f, 1, 1.5f, 1}; glLightfv(GL_LIGHT0, GL_POSITION, p); }
    { float s[4] = {1, 1, 1, 1}; glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, s); glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40); }
    phong_on_fixed();
    glLineWidth(2); glBegin(GL_LINE_STRIP); for (int i = 0; i < 12; i++) { float a = i * 0.55f; glNormal3f(cosf(a), sinf(a), 0.5f); glVertex3f(1.5f * cosf(a), 1.5f * sinf(a), 0); } glEnd(); glPointSize(3); glBegin(GL_POINTS); for (int i = 0; i < 12; i++) { float a = i * 0.55f + 0.2f; glNormal3f(cosf(a), sinf(a), 0.5f); glVertex3f(0.8f * cosf(a), 0.8f * sinf(a), 0); } glEnd();
    phong_off();
    return case_finish();
}
