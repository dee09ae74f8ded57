/* clause: GL 2.1 §2.14.3 colour material tracked per pixel (interpolated colour) */
/* tolerance: phong (within 2 LSB on >= 99.9% of pixels; Mesa reference is the GLSL program in phong.h) */
#include "phong.h"

int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 96);
    phong_view();
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    { float p[4] = {1, 1, 2, 0}; glLightfv(GL_LIGHT0, GL_POSITION, p); }
    { float s[4] = {1, 1, 1, 1}; glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, s); glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40); }
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE); glEnable(GL_COLOR_MATERIAL);
    phong_on();
    glBegin(GL_TRIANGLES); glColor3f(1, 0, 0); glNormal3f(-0.5f, -0.5f, 0.7f); glVertex3f(-1.5f, -1.2f, 0); glColor3f(0, 1, 0); glNormal3f(0.5f, -0.5f, 0.7f); glVertex3f(1.5f, -1.2f, 0); glColor3f(0, 0, 1); glNormal3f(0, 0.6f, 0.8f); glVertex3f(0, 1.5f, 0); glEnd();
    phong_off();
    return case_finish();
}
