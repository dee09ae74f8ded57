/* clause: OSMesa API: GL_UNSIGNED_SHORT RGBA buffer, 16-bit channels (0.5 → 32768); mesa-behaviour.md §5, §3 16-bit buffers */
#include "osmesa_case.h"
int main(int argc, char **argv) {
    enum { W = 16, H = 16 };
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    unsigned short *buf = calloc(W * H * 4, sizeof(unsigned short));
    printf("OSMesaMakeCurrent: %d\n", OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_SHORT, W, H));
    case_info();
    glClearColor(0.5f, 1, 0, 0.25f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    printf("clear (0.5,1,0,0.25): %u %u %u %u\n", buf[0], buf[1], buf[2], buf[3]);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(-1, -1);
    glColor3f(0, 1, 0); glVertex2f(1, -1);
    glColor3f(0, 0, 1); glVertex2f(0, 1);
    glEnd();
    glFinish();
    for (int x = 1; x < 16; x += 3) {
        const unsigned short *p = buf + (4 * W + x) * 4;
        printf("pixel (%d,4): %u %u %u %u\n", x, p[0], p[1], p[2], p[3]);
    }
    GLint bits;
    glGetIntegerv(GL_RED_BITS, &bits);
    printf("GL_RED_BITS %d\n", bits);
    unsigned char *rgba = malloc(W * H * 4);
    for (int i = 0; i < W * H * 4; i++) rgba[i] = (unsigned char)(buf[i] >> 8);
    om_write(argc, argv, rgba, W, H);
    OSMesaDestroyContext(ctx);
    return 0;
}
