/* clause: GL_WIN_phong_shading: a highlight inside one large polygon, which Gouraud cannot show */
/* tolerance: phong (within 2 LSB on >= 99.9% of pixels; Mesa reference is the GLSL program in phong.h) */
#include "phong.h"

int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 96);
    phong_view();
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    { float p[4] = {0.2f, 0.3f, 1.0f, 1}; glLightfv(GL_LIGHT0, GL_POSITION, p); }
    { float s[4] = {1, 1, 1, 1}; glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, s); glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40); }
    phong_on();
    glBegin(GL_TRIANGLES); glNormal3f(0, 0, 1); glVertex3f(-1.8f, -1.8f, 0); glVertex3f(1.8f, -1.8f, 0); glVertex3f(1.8f, 1.8f, 0); glVertex3f(-1.8f, -1.8f, 0); glVertex3f(1.8f, 1.8f, 0); glVertex3f(-1.8f, 1.8f, 0); glEnd();
    phong_off();
    return case_finish();
}
