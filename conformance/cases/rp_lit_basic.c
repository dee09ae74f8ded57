/* clause: GL 2.1 §2.13, §2.14 lit raster colour: directional lights, material, scene ambient, alpha from the diffuse alpha, GL_NORMALIZE and two-sided lighting ignored, an unnormalized normal; docs/mesa-findings.md "Pixel path" §1 (rastpos.c shade_rastpos) */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-10, 10, -10, 10, -10, 10); glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    GLfloat dir[4] = {0.3f, 0.4f, 1, 0}; glLightfv(GL_LIGHT0, GL_POSITION, dir);
    GLfloat dif[4] = {0.8f, 0.6f, 0.4f, 1}; glLightfv(GL_LIGHT0, GL_DIFFUSE, dif);
    GLfloat amb[4] = {0.1f, 0.2f, 0.05f, 1}; glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
    GLfloat md[4] = {0.9f, 0.7f, 0.5f, 0.25f}; glMaterialfv(GL_FRONT, GL_DIFFUSE, md);
    GLfloat ms[4] = {0.5f, 0.5f, 0.5f, 1}; glMaterialfv(GL_FRONT, GL_SPECULAR, ms); glMaterialf(GL_FRONT, GL_SHININESS, 12);
    GLfloat bd[4] = {0, 1, 0, 1}; glMaterialfv(GL_BACK, GL_DIFFUSE, bd);
    float normals[][3] = {{0, 0, 1}, {0, 0, 0.5f}, {0.6f, 0, 0.8f}, {0, 0, -1}, {1, 1, 1}, {0, 2, 0}};
    for (int i = 0; i < 6; i++) {
        glNormal3fv(normals[i]); glRasterPos3f(1, 2, 0.5f);
        char s[64]; snprintf(s, sizeof s, "normal %g %g %g", normals[i][0], normals[i][1], normals[i][2]); px_print_raster(s);
    }
    glEnable(GL_NORMALIZE); glNormal3f(0, 0, 0.5f); glRasterPos3f(1, 2, 0.5f); px_print_raster("GL_NORMALIZE (ignored)");
    glDisable(GL_NORMALIZE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1); glNormal3f(0, 0, -1); glRasterPos3f(1, 2, 0.5f); px_print_raster("two-sided (ignored), normal away");
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
    glColorMaterial(GL_FRONT, GL_DIFFUSE); glEnable(GL_COLOR_MATERIAL); glColor4f(0.5f, 0.25f, 1, 0.75f);
    glNormal3f(0, 0, 1); glRasterPos3f(1, 2, 0.5f); px_print_raster("colour material diffuse");
    glDisable(GL_COLOR_MATERIAL);
    glRotatef(30, 0, 0, 1); glRasterPos3f(1, 2, 0.5f); px_print_raster("rotated modelview (object-space lighting)");
    return case_finish();
}
