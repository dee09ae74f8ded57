/* clause: GL 2.1 §2.13 the raster colour with lighting off: current colours copied unclamped, glGetIntegerv of out-of-range colours, glColor after glRasterPos does not change it; docs/mesa-findings.md "Pixel path" §1 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    px_ortho();
    glColor4f(1.5f, -0.5f, 0.3f, 2.0f); glSecondaryColor3f(0.25f, 2.0f, -1.0f);
    glRasterPos2f(5, 5); px_print_raster("Color4f(1.5,-.5,.3,2) Secondary(.25,2,-1)");
    GLint ic[4]; glGetIntegerv(GL_CURRENT_RASTER_COLOR, ic); printf("integer raster colour %d %d %d %d\n", ic[0], ic[1], ic[2], ic[3]);
    GLboolean bc[4]; glGetBooleanv(GL_CURRENT_RASTER_COLOR, bc); printf("boolean raster colour %d %d %d %d\n", bc[0], bc[1], bc[2], bc[3]);
    GLdouble dc[4]; glGetDoublev(GL_CURRENT_RASTER_COLOR, dc); printf("double raster colour %.17g %.17g %.17g %.17g\n", dc[0], dc[1], dc[2], dc[3]);
    glColor4ub(10, 20, 30, 40); glRasterPos2f(5, 5); px_print_raster("Color4ub(10,20,30,40)");
    glColor3f(0, 1, 0); px_print_raster("after glColor3f without RasterPos");
    glColor4us(0x1234, 0x8000, 0xffff, 0); glRasterPos2f(1, 1); px_print_raster("Color4us");
    return case_finish();
}
