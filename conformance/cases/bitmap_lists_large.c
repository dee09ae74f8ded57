/* clause: GL 2.1 §5.4 glBitmap in display lists (image unpacked at compile time, drawn at once at execution), bitmaps larger than llvmpipe's 512x32 cache drawn directly; docs/mesa-findings.md "Pixel path" §2, §9 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 64);
    px_ortho(); px_clear();
    GLubyte b[4] = {0xA5, 0x5A, 0xFF, 0x81}; GLuint l = glGenLists(1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glNewList(l, GL_COMPILE); glBitmap(8, 4, 0, 0, 10, 0, b); glEndList();
    memset(b, 0, 4); glPixelStorei(GL_UNPACK_LSB_FIRST, 1); glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glColor3f(1, 1, 1); glWindowPos2i(5, 5); glCallList(l); glColor3f(1, 0, 0); glCallList(l); glCallList(l);
    px_print_raster("after three list bitmaps");
    glPixelStorei(GL_UNPACK_LSB_FIRST, 0); glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    static GLubyte big[12 * 40]; for (int i = 0; i < (int)sizeof big; i++) big[i] = (GLubyte)(i * 37 + 11);
    glColor3f(0, 1, 0); glWindowPos2i(40, 2); glBitmap(50, 40, 0, 0, 0, 0, big);
    glColor3f(0, 0, 1); glWindowPos2i(2, 20); glBitmap(7, 33, 0, 0, 0, 0, big);
    GLuint l2 = glGenLists(1); glNewList(l2, GL_COMPILE_AND_EXECUTE); glColor3f(1, 1, 0); glWindowPos2i(12, 20); glBitmap(8, 8, 0, 0, 0, 0, big); glEndList();
    glWindowPos2i(22, 20); glCallList(l2);
    return case_finish();
}
