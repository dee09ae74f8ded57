/* clause: GL 2.1 §2.13 raster texture coordinates through the texture matrix and the raster distance (eye-space length); glWindowPos keeps the current texture coordinates; docs/mesa-findings.md "Pixel path" §1 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 48);
    px_ortho();
    glTexCoord4f(0.5f, 0.25f, 2, 1);
    glMatrixMode(GL_TEXTURE); glTranslatef(1, 2, 3); glScalef(2, 2, 2); glMatrixMode(GL_MODELVIEW);
    glRasterPos2f(5, 6); px_print_raster("texture matrix T(1,2,3)S(2)");
    glWindowPos2f(5, 6); px_print_raster("WindowPos: no texture matrix");
    glMatrixMode(GL_TEXTURE); glLoadIdentity(); glRotatef(90, 0, 0, 1); glMatrixMode(GL_MODELVIEW);
    glTexCoord3f(1, 0, 0.5f); glRasterPos2f(5, 6); px_print_raster("rotated texture matrix");
    glMatrixMode(GL_TEXTURE); glLoadIdentity(); glMatrixMode(GL_MODELVIEW);
    glTranslatef(3, 4, 0); glRasterPos2f(0, 0); px_print_raster("MV T(3,4,0): distance 5");
    glLoadIdentity(); glTranslatef(1, 2, -0.5f); glScalef(1, 3, 1); glRasterPos3f(7, 5, 0.25f); px_print_raster("distance after T and S");
    return case_finish();
}
