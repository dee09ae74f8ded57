/* clause: GL 1.4 glWindowPos{2,3}{s,i,f,d}[v]: window coordinates as given, z mapped by the depth range, w 1, always valid, colours clamped, distance 0; docs/mesa-findings.md "Pixel path" §1 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 48);
    glColor4f(1.5f, -0.5f, 0.3f, 2.0f); glSecondaryColor3f(0.25f, 2.0f, -1.0f);
    glWindowPos2f(3, 3); px_print_raster("WindowPos2f(3,3): colours clamped");
    glWindowPos3f(2.5f, 3.25f, 0.5f); px_print_raster("WindowPos3f(2.5,3.25,0.5)");
    glWindowPos3f(2.5f, 3.25f, 1.5f); px_print_raster("z 1.5 clamped");
    glWindowPos3f(-2.5f, -3.25f, -1); px_print_raster("negative coordinates, z -1");
    glDepthRange(0.2, 0.6); glWindowPos3f(1, 1, 0.5f); px_print_raster("DepthRange(.2,.6) z .5"); glDepthRange(0, 1);
    glWindowPos3d(1e6, 2e6, 0.25); px_print_raster("WindowPos3d far away");
    glWindowPos2i(7, 8); px_print_raster("WindowPos2i");
    glWindowPos2s(9, 9); px_print_raster("WindowPos2s");
    glWindowPos2d(10.75, 11.5); px_print_raster("WindowPos2d");
    glWindowPos3i(1, 2, 1); px_print_raster("WindowPos3i(1,2,1)");
    glWindowPos3s(4, 5, 0); px_print_raster("WindowPos3s");
    { GLfloat v[2] = {2.5f, -2.5f}; glWindowPos2fv(v); px_print_raster("WindowPos2fv: integer get rounds half away"); }
    { GLfloat v[3] = {3.5f, 1.49f, 0.75f}; glWindowPos3fv(v); px_print_raster("WindowPos3fv"); }
    { GLdouble v[3] = {0.5, 0.5, 0.5}; glWindowPos3dv(v); px_print_raster("WindowPos3dv"); }
    { GLint v[2] = {20, 30}; glWindowPos2iv(v); px_print_raster("WindowPos2iv"); }
    { GLshort v[3] = {6, 7, 0}; glWindowPos3sv(v); px_print_raster("WindowPos3sv"); }
    { GLdouble v[2] = {1, 2}; glWindowPos2dv(v); px_print_raster("WindowPos2dv"); }
    { GLshort v[2] = {3, 4}; glWindowPos2sv(v); px_print_raster("WindowPos2sv"); }
    { GLint v[3] = {5, 6, 0}; glWindowPos3iv(v); px_print_raster("WindowPos3iv"); }
    px_ortho(); glRasterPos2f(-10, -10); px_print_raster("invalid RasterPos");
    glWindowPos2f(1, 1); px_print_raster("WindowPos makes it valid again");
    glBegin(GL_POINTS); glWindowPos2f(1, 1); glEnd(); px_err("WindowPos inside Begin/End");
    return case_finish();
}
