/* clause: OSMesa API: OSMESA_RGBA colour buffer with GL_UNSIGNED_BYTE, byte order per pixel (R at 0, G at 1, B at 2, A at 3); mesa-behaviour.md §5 OSMesaMakeCurrent */
#include "osmesa_case.h"
int main(int argc, char **argv) {
    enum { W = 32, H = 32, BPP = 4 };
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx) { printf("OSMesaCreateContextExt(OSMESA_RGBA) returned NULL\n"); return 0; }
    unsigned char *buf = calloc(W * H, BPP), *rgba = calloc(W * H, 4);
    GLboolean ok = OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H);
    printf("OSMesaMakeCurrent: %d\n", ok);
    if (!ok) return 0;
    case_info();
    om_scene(W, H);
    om_hex("background pixel bytes", buf + (W * (H - 1) + W - 1) * BPP, BPP);
    om_hex("pixel (4,3) bytes", buf + (3 * W + 4) * BPP, BPP);
    GLint bits[4];
    glGetIntegerv(GL_RED_BITS, &bits[0]); glGetIntegerv(GL_GREEN_BITS, &bits[1]);
    glGetIntegerv(GL_BLUE_BITS, &bits[2]); glGetIntegerv(GL_ALPHA_BITS, &bits[3]);
    case_print4i("R/G/B/A bits", bits);
    for (int i = 0; i < W * H; i++) {
        rgba[4 * i + 0] = buf[BPP * i + 0];
        rgba[4 * i + 1] = buf[BPP * i + 1];
        rgba[4 * i + 2] = buf[BPP * i + 2];
        rgba[4 * i + 3] = 3 < 0 ? 255 : buf[BPP * i + (3 < 0 ? 0 : 3)];
    }
    om_write(argc, argv, rgba, W, H);
    OSMesaDestroyContext(ctx);
    return 0;
}
