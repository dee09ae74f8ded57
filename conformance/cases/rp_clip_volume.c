/* clause: GL 2.1 §2.13 raster position clipping: validity at the view-volume edges, w = 0 and w < 0, invalid keeps the state; docs/mesa-findings.md "Pixel path" §1 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 48);
    px_ortho();
    glColor4f(0.1f, 0.2f, 0.3f, 0.4f);
    glRasterPos2f(10, 10); px_print_raster("inside");
    glColor4f(0.9f, 0.8f, 0.7f, 0.6f); glTexCoord2f(0.5f, 0.25f);
    glRasterPos2f(-0.5f, 2.5f); px_print_raster("x < 0: invalid, state kept");
    glRasterPos2f(64, 48); px_print_raster("x == w edge (inclusive)");
    glRasterPos2f(64.001f, 10); px_print_raster("x beyond right");
    glRasterPos2f(0, 0); px_print_raster("origin");
    glRasterPos3f(5, 5, 1.0f); px_print_raster("far edge");
    glRasterPos3f(5, 5, -1.0f); px_print_raster("near edge");
    glRasterPos3f(5, 5, -1.0001f); px_print_raster("beyond near");
    glRasterPos3f(5, 5, 0); glRasterPos3f(5, 5, 1.0001f); px_print_raster("beyond far after a valid one");
    glRasterPos4f(0, 0, 0, -1); px_print_raster("w = -1");
    glRasterPos4f(0, 0, 0, 0); px_print_raster("(0,0,0,0) is valid");
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glMatrixMode(GL_MODELVIEW);
    glRasterPos4f(0, 0, 0, 0); px_print_raster("(0,0,0,0) identity projection");
    glRasterPos4f(-2, 1, 0.5f, -2); px_print_raster("w < 0 with |x| <= |w|");
    glRasterPos4f(1, -1, 1, 1); px_print_raster("corner (1,-1,1,1)");
    glMatrixMode(GL_PROJECTION); glFrustum(-1, 1, -1, 1, 1, 10); glMatrixMode(GL_MODELVIEW);
    glRasterPos3f(0, 0, -5); px_print_raster("frustum eye z -5");
    glRasterPos3f(0, 0, -0.5f); px_print_raster("frustum before near");
    glRasterPos3f(1, 2, -5); px_print_raster("frustum (1,2,-5)");
    glRasterPos3f(20, 0, -5); px_print_raster("frustum outside left/right");
    glBegin(GL_POINTS); glRasterPos2f(1, 1); glEnd(); px_err("RasterPos inside Begin/End");
    return case_finish();
}
