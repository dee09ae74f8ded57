/* clause: GL 2.1 §4.3.2 300 random glReadPixels: rectangle (partly outside), format, type, pack state (ALIGNMENT, ROW_LENGTH, SKIP_*, SWAP_BYTES) and colour transfer over a random framebuffer, each destination buffer checked whole (untouched bytes included); docs/mesa-findings.md "Pixel path" §5 */
#include "pixel.h"
#define W 48
#define H 40
static unsigned char fb[W * H * 4], out[64 * 64 * 16 + 512];
int main(int argc, char **argv) {
    case_begin(argc, argv, W, H);
    px_fill(fb, sizeof fb);
    glWindowPos2i(0, 0); glPixelStorei(GL_UNPACK_ALIGNMENT, 1); glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, fb);
    GLfloat z[W * H]; for (int i = 0; i < W * H; i++) z[i] = px_frand(0, 1);
    glEnable(GL_DEPTH_TEST); glDepthFunc(GL_ALWAYS); glDrawPixels(W, H, GL_DEPTH_COMPONENT, GL_FLOAT, z); glDisable(GL_DEPTH_TEST);
    struct { GLenum f, t; } ft[] = {{GL_RGBA, GL_UNSIGNED_BYTE}, {GL_RGB, GL_FLOAT}, {GL_BGRA, GL_UNSIGNED_SHORT}, {GL_LUMINANCE, GL_UNSIGNED_BYTE},
        {GL_LUMINANCE_ALPHA, GL_FLOAT}, {GL_ALPHA, GL_SHORT}, {GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV}, {GL_RGBA, GL_UNSIGNED_INT_10_10_10_2},
        {GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT}, {GL_DEPTH_COMPONENT, GL_FLOAT}, {GL_STENCIL_INDEX, GL_UNSIGNED_BYTE}, {GL_BLUE, GL_INT}, {0x8000, GL_UNSIGNED_BYTE}, {GL_RGBA, 0x140B}};
    for (int it = 0; it < 300; it++) {
        int k = px_rand() % 14;
        int x = (int)(px_rand() % (W + 16)) - 8, y = (int)(px_rand() % (H + 16)) - 8, w = px_rand() % 33, h = px_rand() % 33;
        glPixelStorei(GL_PACK_ALIGNMENT, 1 << (px_rand() % 4));
        glPixelStorei(GL_PACK_ROW_LENGTH, px_rand() % 3 ? 0 : w + (int)(px_rand() % 7));
        glPixelStorei(GL_PACK_SKIP_PIXELS, px_rand() % 3 ? 0 : (int)(px_rand() % 5));
        glPixelStorei(GL_PACK_SKIP_ROWS, px_rand() % 3 ? 0 : (int)(px_rand() % 5));
        glPixelStorei(GL_PACK_SWAP_BYTES, px_rand() % 4 == 0);
        int tr = px_rand() % 5 == 0;
        if (tr) { glPixelTransferf(GL_GREEN_SCALE, px_frand(-1, 2)); glPixelTransferf(GL_ALPHA_BIAS, px_frand(-0.5f, 0.5f)); glPixelTransferf(GL_DEPTH_BIAS, px_frand(-0.5f, 0.5f)); glPixelTransferi(GL_INDEX_OFFSET, (int)(px_rand() % 9)); }
        memset(out, 0xab, sizeof out);
        glReadPixels(x, y, w, h, ft[k].f, ft[k].t, out);
        GLenum e = glGetError();
        if (tr) { glPixelTransferf(GL_GREEN_SCALE, 1); glPixelTransferf(GL_ALPHA_BIAS, 0); glPixelTransferf(GL_DEPTH_BIAS, 0); glPixelTransferi(GL_INDEX_OFFSET, 0); }
        printf("%3d: 0x%04x/0x%04x (%d,%d %dx%d) %s fnv %08x\n", it, ft[k].f, ft[k].t, x, y, w, h, px_err_name(e), px_fnv(out, sizeof out));
    }
    return case_finish();
}
