/* clause: OSMesa API: GL_FLOAT RGBA buffer holds unclamped floats (clear colour outside [0,1]); vertex clamp on by default, off with glClampColor(GL_CLAMP_VERTEX_COLOR, GL_FALSE); mesa-behaviour.md §5, §1.2 */
#include "osmesa_case.h"
int main(int argc, char **argv) {
    enum { W = 16, H = 16 };
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    float *buf = calloc(W * H * 4, sizeof(float));
    printf("OSMesaMakeCurrent: %d\n", OSMesaMakeCurrent(ctx, buf, GL_FLOAT, W, H));
    case_info();
    glClearColor(0.3f, 1.5f, -0.25f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    printf("clear (0.3,1.5,-0.25,0.5): %.7g %.7g %.7g %.7g\n", buf[0], buf[1], buf[2], buf[3]);
    glBegin(GL_TRIANGLES);
    glColor4f(1.5f, -0.5f, 0.25f, 2); glVertex2f(-1, -1); glVertex2f(0, -1); glVertex2f(-1, 0);
    glEnd();
    glClampColor(GL_CLAMP_VERTEX_COLOR, GL_FALSE);
    glBegin(GL_TRIANGLES);
    glColor4f(1.5f, -0.5f, 0.25f, 2); glVertex2f(1, 1); glVertex2f(0, 1); glVertex2f(1, 0);
    glEnd();
    glClampColor(GL_CLAMP_VERTEX_COLOR, GL_TRUE);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(1, -1);
    glColor3f(0, 1, 0); glVertex2f(1, -0.1f);
    glColor3f(0, 0, 1); glVertex2f(0.1f, -1);
    glEnd();
    glFinish();
    const float *p = buf;
    printf("clamped quad pixel (0,0): %.7g %.7g %.7g %.7g\n", p[0], p[1], p[2], p[3]);
    p = buf + ((H - 1) * W + W - 1) * 4;
    printf("unclamped pixel (15,15): %.7g %.7g %.7g %.7g\n", p[0], p[1], p[2], p[3]);
    for (int x = 9; x < 16; x += 2) {
        p = buf + (2 * W + x) * 4;
        printf("smooth pixel (%d,2): %.7g %.7g %.7g %.7g\n", x, p[0], p[1], p[2], p[3]);
    }
    GLint bits;
    glGetIntegerv(GL_RED_BITS, &bits);
    printf("GL_RED_BITS %d\n", bits);
    unsigned char *rgba = malloc(W * H * 4);
    for (int i = 0; i < W * H * 4; i++) {
        float c = buf[i] < 0 ? 0 : buf[i] > 1 ? 1 : buf[i];
        rgba[i] = (unsigned char)lrintf(c * 255.0f);
    }
    om_write(argc, argv, rgba, W, H);
    OSMesaDestroyContext(ctx);
    return 0;
}
