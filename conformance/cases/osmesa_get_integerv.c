/* clause: OSMesa API: OSMesaGetIntegerv WIDTH, HEIGHT, FORMAT, TYPE, ROW_LENGTH, Y_UP, MAX_WIDTH, MAX_HEIGHT; OSMesaGetColorBuffer returns the user pointer, size and format; mesa-behaviour.md §5 */
#include "osmesa_case.h"
int main(int argc, char **argv) {
    (void)argc; (void)argv;
    static const struct { GLint p; const char *n; } q[] = {
        {OSMESA_WIDTH, "OSMESA_WIDTH"}, {OSMESA_HEIGHT, "OSMESA_HEIGHT"}, {OSMESA_FORMAT, "OSMESA_FORMAT"},
        {OSMESA_TYPE, "OSMESA_TYPE"}, {OSMESA_ROW_LENGTH, "OSMESA_ROW_LENGTH"}, {OSMESA_Y_UP, "OSMESA_Y_UP"},
        {OSMESA_MAX_WIDTH, "OSMESA_MAX_WIDTH"}, {OSMESA_MAX_HEIGHT, "OSMESA_MAX_HEIGHT"},
    };
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_BGRA, 16, 0, 0, NULL);
    unsigned char *buf = calloc(24 * 20, 4);
    OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 24, 20);
    case_info();
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 30);
    for (unsigned i = 0; i < sizeof q / sizeof q[0]; i++) {
        GLint v = -1;
        OSMesaGetIntegerv(q[i].p, &v);
        printf("%s: %d (0x%x)\n", q[i].n, v, v);
    }
    GLint w = -1, h = -1, fmt = -1;
    void *p = NULL;
    GLboolean ok = OSMesaGetColorBuffer(ctx, &w, &h, &fmt, &p);
    printf("OSMesaGetColorBuffer: %d %dx%d format 0x%x pointer is the user buffer: %d\n", ok, w, h, fmt, p == buf);
    printf("OSMesaGetCurrentContext is ctx: %d\n", OSMesaGetCurrentContext() == ctx);
    OSMesaDestroyContext(ctx);
    return 0;
}
