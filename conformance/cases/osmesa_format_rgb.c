/* clause: OSMesa API: OSMESA_RGB (3-byte) colour buffer with GL_UNSIGNED_BYTE, full clear only, bytes R,G,B per pixel and glReadPixels of the clear; mesa-behaviour.md §5 OSMesaMakeCurrent */
/* llvmpipe 22.3.6 renders wrong values into 3-byte RGB targets wherever a draw or scissored clear covers
 * part of the buffer (wrong bytes in the user buffer and in glReadPixels; softpipe is right), so this case
 * checks only a full clear and writes no image. */
#include "osmesa_case.h"
int main(int argc, char **argv) {
    (void)argc; (void)argv;
    enum { W = 32, H = 32, BPP = 3 };
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGB, 24, 8, 0, NULL);
    if (!ctx) { printf("OSMesaCreateContextExt(OSMESA_RGB) returned NULL\n"); return 0; }
    unsigned char *buf = calloc(W * H, BPP);
    GLboolean ok = OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H);
    printf("OSMesaMakeCurrent: %d\n", ok);
    if (!ok) return 0;
    case_info();
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    om_hex("pixel (0,0) bytes", buf, BPP);
    om_hex("pixel (31,31) bytes", buf + (W * H - 1) * BPP, BPP);
    om_hex("pixel (5,17) bytes", buf + (17 * W + 5) * BPP, BPP);
    GLint bits[4];
    glGetIntegerv(GL_RED_BITS, &bits[0]); glGetIntegerv(GL_GREEN_BITS, &bits[1]);
    glGetIntegerv(GL_BLUE_BITS, &bits[2]); glGetIntegerv(GL_ALPHA_BITS, &bits[3]);
    case_print4i("R/G/B/A bits", bits);
    for (int x = 2; x < W; x += 12) {
        GLubyte p[4];
        glReadPixels(x, 6, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
        printf("glReadPixels (%d,6): %u %u %u %u\n", x, p[0], p[1], p[2], p[3]);
    }
    OSMesaDestroyContext(ctx);
    return 0;
}
