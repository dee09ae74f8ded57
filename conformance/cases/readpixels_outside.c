/* clause: GL 2.1 §4.3.2 glReadPixels of rectangles partly or wholly outside the window: pixels outside are not written (Mesa clips the read: _mesa_clip_readpixels), the rest land where the pack state puts them; zero and negative sizes; docs/mesa-findings.md "Pixel path" §5 */
#include "pixel.h"
static unsigned char fb[16 * 12 * 4], buf[4096];
static void rd(const char *what, int x, int y, int w, int h) {
    memset(buf, 0xab, sizeof buf);
    glReadPixels(x, y, w, h, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    GLenum e = glGetError();
    int written = 0; for (size_t i = 0; i < sizeof buf; i++) written += buf[i] != 0xab;
    printf("%-30s (%d,%d %dx%d) %s fnv %08x bytes changed %d\n", what, x, y, w, h, px_err_name(e), px_fnv(buf, sizeof buf), written);
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 12);
    px_fill(fb, sizeof fb);
    for (int i = 0; i < 16 * 12; i++) fb[4 * i + 3] = 0xff;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glWindowPos2i(0, 0); glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, fb);
    rd("inside", 2, 2, 4, 4);
    rd("left edge", -3, 2, 6, 4); rd("bottom edge", 2, -2, 4, 5); rd("right/top", 13, 10, 6, 6);
    rd("all around", -2, -2, 20, 16); rd("wholly left", -10, 0, 5, 5); rd("wholly above", 0, 12, 5, 5);
    rd("zero width", 0, 0, 0, 5); rd("negative height", 0, 0, 5, -1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 10); glPixelStorei(GL_PACK_SKIP_PIXELS, 1); glPixelStorei(GL_PACK_SKIP_ROWS, 2);
    rd("clipped with pack skips", -3, -1, 7, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0); glPixelStorei(GL_PACK_SKIP_PIXELS, 0); glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    GLuint z[64]; memset(z, 0xab, sizeof z);
    glReadPixels(-2, -2, 4, 4, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z); px_err("depth clipped");
    for (int i = 0; i < 16; i++) printf(" %08x", z[i]); printf("\n");
    GLubyte s[64]; memset(s, 0xab, sizeof s);
    glReadPixels(14, 10, 4, 4, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s); px_err("stencil clipped");
    for (int i = 0; i < 16; i++) printf(" %02x", s[i]); printf("\n");
    return case_finish();
}
