/* clause: OSMesa API: OSMesaMakeCurrent failures (OSMESA_BGR, RGBA with GL_UNSIGNED_SHORT_5_6_5, zero size) and release with NULL; OSMesaCreateContextAttribs bad attribute/negative bits give NULL; mesa-behaviour.md §5 */
#include "osmesa_case.h"
int main(int argc, char **argv) {
    (void)argc; (void)argv;
    unsigned char *buf = calloc(16 * 16, 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    printf("RGBA ctx created: %d\n", ctx != NULL);
    printf("MakeCurrent RGBA/UNSIGNED_BYTE 16x16: %d\n", OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 16, 16));
    case_info();
    printf("MakeCurrent RGBA/UNSIGNED_SHORT_5_6_5: %d\n", OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_SHORT_5_6_5, 16, 16));
    printf("MakeCurrent width 0: %d\n", OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 0, 16));
    printf("MakeCurrent height -1: %d\n", OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 16, -1));
    printf("release MakeCurrent(NULL,NULL): %d\n", OSMesaMakeCurrent(NULL, NULL, 0, 0, 0));
    printf("current after release is NULL: %d\n", OSMesaGetCurrentContext() == NULL);
    OSMesaContext bgr = OSMesaCreateContextExt(OSMESA_BGR, 24, 8, 0, NULL);
    printf("BGR ctx created: %d\n", bgr != NULL);
    if (bgr) printf("MakeCurrent BGR/UNSIGNED_BYTE: %d\n", OSMesaMakeCurrent(bgr, buf, GL_UNSIGNED_BYTE, 16, 16));
    printf("bad format 0x1234 ctx is NULL: %d\n", OSMesaCreateContextExt(0x1234, 24, 8, 0, NULL) == NULL);
    int bad[] = {0x9999, 1, 0};
    printf("Attribs with unknown attribute is NULL: %d\n", OSMesaCreateContextAttribs(bad, NULL) == NULL);
    int neg[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, -1, 0};
    printf("Attribs with depth -1 is NULL: %d\n", OSMesaCreateContextAttribs(neg, NULL) == NULL);
    int prof[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_PROFILE, 0x1234, 0};
    printf("Attribs with bad profile is NULL: %d\n", OSMesaCreateContextAttribs(prof, NULL) == NULL);
    int good[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 16, OSMESA_STENCIL_BITS, 0, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
    OSMesaContext g = OSMesaCreateContextAttribs(good, NULL);
    printf("Attribs compat depth 16 created: %d\n", g != NULL);
    if (g && OSMesaMakeCurrent(g, buf, GL_UNSIGNED_BYTE, 16, 16)) {
        GLint db;
        glGetIntegerv(GL_DEPTH_BITS, &db);
        printf("GL_DEPTH_BITS %d\n", db);
    }
    printf("GetProcAddress(glVertex3f) non-NULL: %d\n", OSMesaGetProcAddress("glVertex3f") != NULL);
    printf("GetProcAddress(OSMesaGetDepthBuffer) is the function: %d\n", OSMesaGetProcAddress("OSMesaGetDepthBuffer") == (OSMESAproc)OSMesaGetDepthBuffer);
    return 0;
}
