/* clause: GL 2.1 §2.13, §2.14 lit raster colour with positional lights, attenuation, spots, local viewer, separate specular (secondary raster colour), and the eye-space mode using the object-space vertex; docs/mesa-findings.md "Pixel path" §1 (rastpos.c shade_rastpos) */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-100, 100, -100, 100, -100, 100); glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_LIGHT1);
    GLfloat p0[4] = {0, 0, 0, 1}; glLightfv(GL_LIGHT0, GL_POSITION, p0);
    GLfloat z[4] = {0, 0, 0, 1}; glLightModelfv(GL_LIGHT_MODEL_AMBIENT, z);
    GLfloat p1[4] = {4, 3, 8, 2}; glLightfv(GL_LIGHT1, GL_POSITION, p1);
    GLfloat d1[4] = {0.2f, 0.9f, 0.5f, 1}; glLightfv(GL_LIGHT1, GL_DIFFUSE, d1); glLightfv(GL_LIGHT1, GL_SPECULAR, d1);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0.5f); glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.05f); glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.01f);
    GLfloat ms[4] = {0.7f, 0.6f, 0.5f, 1}; glMaterialfv(GL_FRONT, GL_SPECULAR, ms); glMaterialf(GL_FRONT, GL_SHININESS, 20);
    glNormal3f(0, 0, 1);
    glTranslatef(0, 0, -5); glRasterPos3f(1, 0, 0); px_print_raster("MV T(0,0,-5), vertex (1,0,0): object vertex used");
    glLoadIdentity(); glRasterPos3f(1, 0, -5); px_print_raster("MV I, vertex (1,0,-5)");
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1); glRasterPos3f(2, 1, -3); px_print_raster("local viewer");
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR); glRasterPos3f(2, 1, -3); px_print_raster("separate specular");
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 0);
    GLfloat sd[3] = {-0.2f, -0.1f, -1}; glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, sd); glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 30); glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 4);
    glRasterPos3f(2, 1, -3); px_print_raster("spot cutoff 30 exponent 4");
    glRasterPos3f(20, 1, -3); px_print_raster("outside the spot cone");
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 180);
    GLfloat dir[4] = {0, 1, 1, 0}; glLightfv(GL_LIGHT0, GL_POSITION, dir);
    GLfloat sd0[3] = {0, -1, -1}; glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, sd0); glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45);
    glRasterPos3f(0, 0, 0); px_print_raster("directional spot light");
    glScalef(2, 2, 2); glNormal3f(0.5f, 0.5f, 0.7f); glRasterPos3f(3, 1, -2); px_print_raster("scaled modelview");
    return case_finish();
}
