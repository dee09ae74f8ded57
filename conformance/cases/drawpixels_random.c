/* clause: GL 2.1 §3.6.4-3.6.5 200 random glDrawPixels calls: format, type, size, unpack state, zoom (integer, fractional, negative), fractional raster positions partly outside the window, transfer scale/bias and per-fragment state, each image checked by checksum; docs/mesa-findings.md "Pixel path" §3 */
#include "pixel.h"
#define W 80
#define H 60
static unsigned char data[40 * 40 * 16 + 256];
int main(int argc, char **argv) {
    case_begin(argc, argv, W, H);
    px_ortho();
    struct { GLenum f, t; } ft[] = {{GL_RGBA, GL_UNSIGNED_BYTE}, {GL_RGB, GL_UNSIGNED_BYTE}, {GL_BGRA, GL_UNSIGNED_BYTE}, {GL_LUMINANCE, GL_UNSIGNED_BYTE},
        {GL_LUMINANCE_ALPHA, GL_UNSIGNED_SHORT}, {GL_RGBA, GL_FLOAT}, {GL_RGB, GL_SHORT}, {GL_ALPHA, GL_UNSIGNED_INT}, {GL_RGB, GL_UNSIGNED_SHORT_5_6_5},
        {GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4_REV}, {GL_BGRA, GL_UNSIGNED_INT_2_10_10_10_REV}, {GL_RGBA, GL_BYTE}, {GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT},
        {GL_STENCIL_INDEX, GL_UNSIGNED_BYTE}, {0x8000, GL_UNSIGNED_BYTE}, {GL_RED, GL_FLOAT}};
    float zooms[] = {1, 1, 1, 2, 0.5f, -1, 1.5f, -2.5f, 0.75f, 3};
    for (int it = 0; it < 200; it++) {
        glClearColor(0.1f, 0.2f, 0.3f, 1); glClearDepth(0.5); glClearStencil(0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        int k = px_rand() % 16;
        int w = 1 + px_rand() % 30, h = 1 + px_rand() % 30;
        px_fill(data, sizeof data);
        if (ft[k].t == GL_FLOAT) { float *f = (float *)data; for (size_t i = 0; i < sizeof data / 4; i++) f[i] = px_frand(-0.25f, 1.25f); }
        int al = 1 << (px_rand() % 4);
        int rl = px_rand() % 3 ? 0 : w + (int)(px_rand() % 5);
        int sp = px_rand() % 3 ? 0 : (int)(px_rand() % 4);
        int sr = px_rand() % 3 ? 0 : (int)(px_rand() % 4);
        /* SWAP_BYTES with SKIP_* reads unswapped heap bytes in Mesa (texstore_rgba swaps
           before applying the skips; docs/mesa-findings.md), so it is drawn only unskipped. */
        int sw = px_rand() % 4 == 0 && sp == 0 && sr == 0;
        float zx = zooms[px_rand() % 10], zy = zooms[px_rand() % 10];
        glPixelStorei(GL_UNPACK_ALIGNMENT, al); glPixelStorei(GL_UNPACK_ROW_LENGTH, rl); glPixelStorei(GL_UNPACK_SKIP_PIXELS, sp);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, sr); glPixelStorei(GL_UNPACK_SWAP_BYTES, sw); glPixelZoom(zx, zy);
        int s = px_rand() % 6;
        if (s == 1) { glPixelTransferf(GL_RED_SCALE, px_frand(-1, 2)); glPixelTransferf(GL_BLUE_BIAS, px_frand(-0.5f, 0.5f)); glPixelTransferf(GL_DEPTH_SCALE, px_frand(0, 2)); }
        if (s == 2) { glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA); }
        if (s == 3) { glEnable(GL_DEPTH_TEST); glDepthFunc(GL_LESS); }
        if (s == 4) { glEnable(GL_SCISSOR_TEST); glScissor(px_rand() % 40, px_rand() % 30, 10 + px_rand() % 40, 10 + px_rand() % 30); }
        if (s == 5) { glEnable(GL_ALPHA_TEST); glAlphaFunc(GL_GREATER, px_frand(0, 1)); }
        float rx = px_frand(-10, W), ry = px_frand(-10, H), rz = px_frand(0, 1);
        glWindowPos3f(rx, ry, rz);
        glDrawPixels(w, h, ft[k].f, ft[k].t, data);
        GLenum e = glGetError();
        glPixelTransferf(GL_RED_SCALE, 1); glPixelTransferf(GL_BLUE_BIAS, 0); glPixelTransferf(GL_DEPTH_SCALE, 1);
        glDisable(GL_BLEND); glDisable(GL_DEPTH_TEST); glDisable(GL_SCISSOR_TEST); glDisable(GL_ALPHA_TEST);
        printf("%3d: fmt 0x%04x type 0x%04x %dx%d align %d rl %d skip %d,%d swap %d zoom %g,%g at %.9g,%.9g,%.9g state %d %s", it, ft[k].f, ft[k].t, w, h, al, rl, sp, sr, sw, zx, zy, rx, ry, rz, s, px_err_name(e));
        px_hash("", GL_RGBA, 0, 0, W, H);
        if (ft[k].f == GL_DEPTH_COMPONENT) px_hash("  depth", GL_DEPTH_COMPONENT, 0, 0, W, H);
        if (ft[k].f == GL_STENCIL_INDEX) px_hash("  stencil", GL_STENCIL_INDEX, 0, 0, W, H);
    }
    return case_finish();
}
