/* clause: GL 2.1 §2.13 glRasterPos forms and defaults (z 0, w 1), initial raster state; docs/mesa-findings.md "Pixel path" §1 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 48);
    px_print_raster("initial");
    px_ortho();
    glRasterPos2s(3, 4); px_print_raster("RasterPos2s(3,4)");
    glRasterPos2i(5, 6); px_print_raster("RasterPos2i(5,6)");
    glRasterPos2f(10.3f, 20.7f); px_print_raster("RasterPos2f(10.3,20.7)");
    glRasterPos2d(10.5, 20.5); px_print_raster("RasterPos2d(10.5,20.5)");
    glRasterPos3s(1, 2, 0); px_print_raster("RasterPos3s(1,2,0)");
    glRasterPos3i(7, 8, 0); px_print_raster("RasterPos3i(7,8,0)");
    glRasterPos3f(5, 5, 0.5f); px_print_raster("RasterPos3f(5,5,0.5)");
    glRasterPos3d(5.25, 6.75, -0.5); px_print_raster("RasterPos3d(5.25,6.75,-0.5)");
    glRasterPos4s(2, 4, 0, 2); px_print_raster("RasterPos4s(2,4,0,2)");
    glRasterPos4i(10, 20, 0, 4); px_print_raster("RasterPos4i(10,20,0,4)");
    glRasterPos4f(10, 20, 0.5f, 2); px_print_raster("RasterPos4f(10,20,0.5,2)");
    glRasterPos4d(9, 3, -0.25, 1.5); px_print_raster("RasterPos4d(9,3,-0.25,1.5)");
    { GLshort v[2] = {11, 12}; glRasterPos2sv(v); px_print_raster("RasterPos2sv"); }
    { GLint v[3] = {13, 14, 0}; glRasterPos3iv(v); px_print_raster("RasterPos3iv"); }
    { GLfloat v[4] = {15.5f, 16.25f, 0.75f, 1}; glRasterPos4fv(v); px_print_raster("RasterPos4fv"); }
    { GLdouble v[2] = {17.125, 18.0625}; glRasterPos2dv(v); px_print_raster("RasterPos2dv"); }
    { GLshort v[3] = {1, 1, 1}; glRasterPos3sv(v); px_print_raster("RasterPos3sv"); }
    { GLint v[4] = {4, 4, 0, 2}; glRasterPos4iv(v); px_print_raster("RasterPos4iv"); }
    { GLdouble v[3] = {3, 2, 0.125}; glRasterPos3dv(v); px_print_raster("RasterPos3dv"); }
    { GLfloat v[2] = {8, 9}; glRasterPos2fv(v); px_print_raster("RasterPos2fv"); }
    { GLint v[2] = {30, 40}; glRasterPos2iv(v); px_print_raster("RasterPos2iv"); }
    { GLfloat v[3] = {30, 40, -1}; glRasterPos3fv(v); px_print_raster("RasterPos3fv"); }
    { GLshort v[4] = {6, 6, 0, 3}; glRasterPos4sv(v); px_print_raster("RasterPos4sv"); }
    { GLdouble v[4] = {6, 6, 0, 3}; glRasterPos4dv(v); px_print_raster("RasterPos4dv"); }
    { GLint ri; glGetIntegerv(GL_CURRENT_RASTER_INDEX, &ri); printf("GL_CURRENT_RASTER_INDEX %d\n", ri); }
    return case_finish();
}
