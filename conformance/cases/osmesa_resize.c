/* clause: OSMesa API: a later OSMesaMakeCurrent with another buffer size reallocates the framebuffer but keeps the viewport (set only on the first MakeCurrent); mesa-behaviour.md §4.1 viewport, §5 */
#include "osmesa_case.h"
int main(int argc, char **argv) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    unsigned char *b1 = calloc(32 * 16, 4), *b2 = calloc(48 * 40, 4);
    OSMesaMakeCurrent(ctx, b1, GL_UNSIGNED_BYTE, 32, 16);
    case_info();
    GLint vp[4], w, h;
    glGetIntegerv(GL_VIEWPORT, vp);
    case_print4i("viewport after first MakeCurrent 32x16", vp);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    OSMesaMakeCurrent(ctx, b2, GL_UNSIGNED_BYTE, 48, 40);
    glGetIntegerv(GL_VIEWPORT, vp);
    case_print4i("viewport after MakeCurrent 48x40", vp);
    OSMesaGetIntegerv(OSMESA_WIDTH, &w);
    OSMesaGetIntegerv(OSMESA_HEIGHT, &h);
    printf("OSMESA_WIDTH %d OSMESA_HEIGHT %d\n", w, h);
    /* draw with the stale 32x16 viewport, then with a full one */
    om_scene(32, 16);
    glViewport(0, 0, 48, 40);
    glColor3f(1, 1, 0);
    glRectf(0.5f, 0.5f, 0.95f, 0.95f);
    glFinish();
    printf("b1 first pixel after second MakeCurrent: %u %u %u %u\n", b1[0], b1[1], b1[2], b1[3]);
    om_write(argc, argv, b2, 48, 40);
    OSMesaDestroyContext(ctx);
    return 0;
}
