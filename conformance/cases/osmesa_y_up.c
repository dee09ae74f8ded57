/* clause: OSMesa API: OSMesaPixelStore(OSMESA_Y_UP, 0|1): with 1 (default) row 0 is the bottom row, with 0 the top; OSMesaGetIntegerv(OSMESA_Y_UP); mesa-behaviour.md §5 */
#include "osmesa_case.h"
int main(int argc, char **argv) {
    enum { W = 16, H = 8 };
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    unsigned char *buf = calloc(W * H, 4), *both = calloc(W * 2 * H, 4);
    OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H);
    case_info();
    GLint v;
    OSMesaGetIntegerv(OSMESA_Y_UP, &v);
    printf("default OSMESA_Y_UP %d\n", v);
    for (int pass = 0; pass < 2; pass++) {
        OSMesaPixelStore(OSMESA_Y_UP, pass == 0 ? 1 : 0);
        OSMesaGetIntegerv(OSMESA_Y_UP, &v);
        memset(buf, 0, W * H * 4);
        om_scene(W, H);
        glColor3f(1, 1, 0);
        glRectf(-1, -1, 1, -0.75f);   /* the bottom GL row */
        glFinish();
        printf("Y_UP %d: buffer row 0 first pixel %u %u %u, last row %u %u %u\n", v, buf[0], buf[1], buf[2],
               buf[(H - 1) * W * 4], buf[(H - 1) * W * 4 + 1], buf[(H - 1) * W * 4 + 2]);
        /* the image shows the raw buffer rows bottom-first: left half Y_UP=1, right half Y_UP=0 */
        for (int y = 0; y < H; y++) memcpy(both + (y * 2 * W + pass * W) * 4, buf + y * W * 4, W * 4);
    }
    om_write(argc, argv, both, 2 * W, H);
    OSMesaDestroyContext(ctx);
    return 0;
}
