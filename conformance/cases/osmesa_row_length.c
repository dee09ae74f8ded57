/* clause: OSMesa API: OSMesaPixelStore(OSMESA_ROW_LENGTH, n) sets the row stride in pixels; pixels past the width untouched; OSMesaGetIntegerv(OSMESA_ROW_LENGTH); mesa-behaviour.md §5 buffer layout */
#include "osmesa_case.h"
int main(int argc, char **argv) {
    enum { W = 12, H = 10, STRIDE = 20 };
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    unsigned char *buf = malloc(STRIDE * H * 4);
    memset(buf, 0x55, STRIDE * H * 4);
    OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H);
    case_info();
    GLint v;
    OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
    printf("default OSMESA_ROW_LENGTH %d\n", v);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, STRIDE);
    OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
    printf("OSMESA_ROW_LENGTH %d\n", v);
    om_scene(W, H);
    om_hex("row 1 pixel 0", buf + STRIDE * 4, 4);
    om_hex("row 0 pixel 12 (past width)", buf + W * 4, 4);
    om_hex("row 0 pixel 19", buf + 19 * 4, 4);
    /* the image is the whole STRIDE-wide buffer, so untouched bytes show as 0x55 */
    om_write(argc, argv, buf, STRIDE, H);
    OSMesaDestroyContext(ctx);
    return 0;
}
