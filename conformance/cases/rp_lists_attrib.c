/* clause: GL 2.1 §5.4 glRasterPos/glWindowPos compiled into display lists, §6.1.14 GL_CURRENT_BIT saves and restores the raster position; docs/mesa-findings.md "Pixel path" §9 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    px_ortho();
    GLuint l = glGenLists(2);
    glNewList(l, GL_COMPILE); glColor3f(0.5f, 0.25f, 0.125f); glRasterPos2f(3, 4); glEndList();
    glNewList(l + 1, GL_COMPILE_AND_EXECUTE); glWindowPos3f(7, 8, 0.25f); glEndList();
    px_print_raster("after COMPILE_AND_EXECUTE WindowPos");
    glCallList(l); px_print_raster("after CallList RasterPos");
    glPushAttrib(GL_CURRENT_BIT);
    glColor3f(1, 1, 1); glRasterPos2f(-5, -5); px_print_raster("invalid inside push");
    glPopAttrib(); px_print_raster("after PopAttrib(CURRENT_BIT)");
    glPushAttrib(GL_LIGHTING_BIT); glRasterPos2f(9, 9); glPopAttrib(); px_print_raster("PopAttrib(LIGHTING_BIT) keeps it");
    return case_finish();
}
