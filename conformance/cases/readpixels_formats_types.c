/* clause: GL 2.1 §4.3.2 glReadPixels of a random RGBA8 framebuffer in every colour format (incl. BGR, BGRA, ABGR_EXT, RG, luminance) with every scalar type incl. GL_HALF_FLOAT: Mesa's unorm conversions and the float luminance path, as checksums of the packed bytes; docs/mesa-findings.md "Pixel path" §5 */
#include "pixel.h"
#define W 40
#define H 24
static unsigned char fb[W * H * 4], buf[W * H * 4 * 4 + 64];
int main(int argc, char **argv) {
    case_begin(argc, argv, W, H);
    px_fill(fb, sizeof fb);
    for (int i = 0; i < 256; i++) { fb[4 * i] = (unsigned char)i; fb[4 * i + 1] = (unsigned char)(255 - i); fb[4 * i + 2] = (unsigned char)(i ^ 0x5a); fb[4 * i + 3] = (unsigned char)(i * 7); }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1); glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glWindowPos2i(0, 0); glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, fb);
    static const GLenum fmts[] = {GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, 0x8000, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA, GL_RED, GL_GREEN, GL_BLUE, 0x8227};
    static const char *fn[] = {"RGBA", "RGB", "BGRA", "BGR", "ABGR", "LUMINANCE", "LUMINANCE_ALPHA", "ALPHA", "RED", "GREEN", "BLUE", "RG"};
    static const int nc[] = {4, 3, 4, 3, 4, 1, 2, 1, 1, 1, 1, 2};
    static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT, 0x140B};
    static const char *tn[] = {"UNSIGNED_BYTE", "BYTE", "UNSIGNED_SHORT", "SHORT", "UNSIGNED_INT", "INT", "FLOAT", "HALF_FLOAT"};
    static const int ts[] = {1, 1, 2, 2, 4, 4, 4, 2};
    for (int f = 0; f < 12; f++)
        for (int t = 0; t < 8; t++) {
            memset(buf, 0xab, sizeof buf);
            glReadPixels(0, 0, W, H, fmts[f], types[t], buf);
            GLenum e = glGetError();
            size_t n = (size_t)W * H * nc[f] * ts[t];
            printf("%-15s %-14s %s fnv %08x tail %02x", fn[f], tn[t], px_err_name(e), px_fnv(buf, n), buf[n]);
            printf(" first");
            for (size_t b = 0; b < (size_t)nc[f] * ts[t] && b < 16; b++) printf(" %02x", buf[(size_t)(257 * nc[f] * ts[t]) + b]);
            printf("\n");
        }
    return case_finish();
}
