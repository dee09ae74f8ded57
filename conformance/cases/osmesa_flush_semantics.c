/* clause: OSMesa API: the user buffer is written only at glFlush/glFinish and its old contents are not loaded; glReadPixels is current without glFinish; mesa-behaviour.md §5 buffer semantics */
#include "osmesa_case.h"
int main(int argc, char **argv) {
    enum { W = 8, H = 8 };
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    unsigned char *buf = malloc(W * H * 4);
    memset(buf, 0x55, W * H * 4);
    OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H);
    case_info();
    glFinish();
    printf("after glFinish with no drawing: first byte 0x%02x\n", buf[0]);
    memset(buf, 0x55, W * H * 4);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    GLubyte p[4];
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    printf("after glClear, no flush: user buffer 0x%02x, glReadPixels %u %u %u %u\n", buf[0], p[0], p[1], p[2], p[3]);
    glFlush();
    printf("after glFlush: user buffer %u %u %u %u\n", buf[0], buf[1], buf[2], buf[3]);
    glColor3f(0, 1, 0);
    glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
    printf("after draw, no flush: centre byte %u\n", buf[(4 * W + 4) * 4 + 1]);
    glFinish();
    printf("after glFinish: centre %u %u %u %u\n", buf[(4 * W + 4) * 4], buf[(4 * W + 4) * 4 + 1], buf[(4 * W + 4) * 4 + 2], buf[(4 * W + 4) * 4 + 3]);
    om_write(argc, argv, buf, W, H);
    OSMesaDestroyContext(ctx);
    return 0;
}
