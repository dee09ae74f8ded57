/* clause: GL 2.1 §3.7 the raster position moves by (xmove, ymove) in f32 without re-clipping, a NULL bitmap only moves it, an invalid position draws nothing and does not move, negative sizes are errors, a NULL bitmap compiled into a list is GL_OUT_OF_MEMORY and records nothing; docs/mesa-findings.md "Pixel path" §2 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    px_ortho(); px_clear();
    glRasterPos2f(1, 1); glBitmap(0, 0, 0, 0, 2.5f, -0.25f, NULL); px_print_raster("NULL bitmap move (2.5,-0.25)");
    glBitmap(0, 0, 0, 0, 0.1f, 0.1f, NULL); px_print_raster("+0.1 in f32");
    glBitmap(0, 0, 0, 0, 1000, 0, NULL); px_print_raster("+1000: still valid");
    glBitmap(-1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80"); px_err("width -1");
    glBitmap(1, -1, 0, 0, 0, 0, (const GLubyte *)"\x80"); px_err("height -1");
    glRasterPos2f(-5, -5); glBitmap(1, 1, 0, 0, 3, 3, (const GLubyte *)"\x80"); px_print_raster("invalid: no move"); px_err("no error");
    glBitmap(-1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80"); px_err("invalid raster pos + width -1");
    glColor3f(0, 1, 0); glWindowPos2i(2, 2);
    for (int i = 0; i < 6; i++) glBitmap(2, 2, 0.5f, 0, 3.25f, 1.5f, (const GLubyte *)"\xC0\xC0\xC0\xC0");
    px_print_raster("after six 2x2 bitmaps moving (3.25,1.5)");
    glBitmap(0, 0, 0, 0, -10, 20, (const GLubyte *)"\xff"); px_print_raster("0x0 with data moves too");
    GLuint l = glGenLists(1); glNewList(l, GL_COMPILE); glBitmap(0, 0, 0, 0, 1.5f, 2, NULL); glEndList();
    glCallList(l); glCallList(l); px_print_raster("two NULL bitmaps from a list");
    px_err("the list compile of a NULL bitmap"); glBegin(GL_POINTS); glBitmap(0, 0, 0, 0, 1, 1, NULL); glEnd(); px_err("Bitmap inside Begin/End");
    return case_finish();
}
