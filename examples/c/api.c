/* OSMesa/GL plumbing facts, one "key: value" line each, for comparing fixedgl with Mesa:
 * which format/type pairs OSMesaMakeCurrent accepts and the bytes a glClear leaves in the
 * user buffer for each, Y_UP and ROW_LENGTH layouts, when the user buffer is written,
 * OSMesaGetIntegerv, OSMesaGetDepthBuffer/GetColorBuffer, resize, errors, GetProcAddress.
 * Lines starting with '!' are implementation-specific and are not compared.
 * Usage: api */
#include <string.h>
#include <GL/osmesa.h>
#include "common.h"

static void dump(const char *key, const unsigned char *p, int n)
{
    printf("%s:", key);
    for (int i = 0; i < n; i++)
        printf(" %02x", p[i]);
    printf("\n");
}

static void formats(void)
{
    const GLenum fmts[] = {OSMESA_RGBA, OSMESA_BGRA, OSMESA_ARGB, OSMESA_RGB, OSMESA_BGR, OSMESA_RGB_565};
    const char *fn[] = {"RGBA", "BGRA", "ARGB", "RGB", "BGR", "RGB_565"};
    const GLenum types[] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_FLOAT, GL_UNSIGNED_SHORT_5_6_5};
    const char *tn[] = {"UNSIGNED_BYTE", "UNSIGNED_SHORT", "FLOAT", "UNSIGNED_SHORT_5_6_5"};
    for (int f = 0; f < 6; f++) {
        for (int t = 0; t < 4; t++) {
            OSMesaContext c = OSMesaCreateContextExt(fmts[f], 0, 0, 0, NULL);
            unsigned char buf[4 * 4 * 16];
            memset(buf, 0xee, sizeof buf);
            GLboolean ok = OSMesaMakeCurrent(c, buf, types[t], 4, 4);
            printf("makecurrent %s %s: %d\n", fn[f], tn[t], ok);
            if (ok) {
                glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
                glClear(GL_COLOR_BUFFER_BIT);
                glFinish();
                char key[80];
                snprintf(key, sizeof key, "clear %s %s", fn[f], tn[t]);
                dump(key, buf, 16);
                GLint v;
                OSMesaGetIntegerv(OSMESA_FORMAT, &v);
                printf("format %s %s: 0x%x\n", fn[f], tn[t], v);
                OSMesaGetIntegerv(OSMESA_TYPE, &v);
                printf("type %s %s: 0x%x\n", fn[f], tn[t], v);
                GLint bits[6];
                const GLenum bn[6] = {GL_RED_BITS, GL_GREEN_BITS, GL_BLUE_BITS, GL_ALPHA_BITS, GL_DEPTH_BITS,
                                      GL_STENCIL_BITS};
                for (int k = 0; k < 6; k++)
                    glGetIntegerv(bn[k], &bits[k]);
                printf("bits %s %s: %d %d %d %d depth %d stencil %d\n", fn[f], tn[t], bits[0], bits[1], bits[2],
                       bits[3], bits[4], bits[5]);
            }
            OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
            OSMesaDestroyContext(c);
        }
    }
}

/* A 3x2 image, left column and bottom row scissor-cleared to other colours. */
static void layout(int y_up, int row_length)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    unsigned char buf[4 * 8 * 2];
    memset(buf, 0, sizeof buf);
    OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 3, 2);
    OSMesaPixelStore(OSMESA_Y_UP, y_up);
    if (row_length)
        OSMesaPixelStore(OSMESA_ROW_LENGTH, row_length);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 3, 1);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(0, 0, 1, 2);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glFinish();
    char key[64];
    snprintf(key, sizeof key, "layout y_up=%d row_length=%d", y_up, row_length);
    dump(key, buf, sizeof buf);
    GLint v;
    OSMesaGetIntegerv(OSMESA_Y_UP, &v);
    printf("getintegerv Y_UP after %d: %d\n", y_up, v);
    OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
    printf("getintegerv ROW_LENGTH after %d: %d\n", row_length, v);
    unsigned char rp[4 * 3 * 2];
    glReadPixels(0, 0, 3, 2, GL_RGBA, GL_UNSIGNED_BYTE, rp);
    dump("readpixels 3x2", rp, sizeof rp);
    OSMesaDestroyContext(c);
}

/* A float buffer stores unclamped colours until OSMesaColorClamp(GL_TRUE). */
static void color_clamp(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    float buf[4 * 4];
    OSMesaMakeCurrent(c, buf, GL_FLOAT, 2, 2);
    glClearColor(2.0f, -1.0f, 0.5f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    printf("float clear unclamped: %g %g %g %g\n", buf[0], buf[1], buf[2], buf[3]);
    glBegin(GL_QUADS);
    glColor4f(3.0f, -2.0f, 0.25f, 1.0f);
    glVertex2f(-1, -1); glVertex2f(1, -1); glVertex2f(1, 1); glVertex2f(-1, 1);
    glEnd();
    glFinish();
    printf("float quad unclamped: %g %g %g %g\n", buf[0], buf[1], buf[2], buf[3]);
    OSMesaColorClamp(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    printf("float clear clamped: %g %g %g %g\n", buf[0], buf[1], buf[2], buf[3]);
    glBegin(GL_QUADS);
    glColor4f(3.0f, -2.0f, 0.25f, 1.0f);
    glVertex2f(-1, -1); glVertex2f(1, -1); glVertex2f(1, 1); glVertex2f(-1, 1);
    glEnd();
    glFinish();
    printf("float quad clamped: %g %g %g %g\n", buf[0], buf[1], buf[2], buf[3]);
    printf("float error: 0x%x\n", glGetError());
    OSMesaDestroyContext(c);
}

/* Two contexts on one thread keep separate state. */
static void two_contexts(void)
{
    unsigned char a[4 * 4], b[4 * 4];
    OSMesaContext ca = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    OSMesaContext cb = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    OSMesaMakeCurrent(ca, a, GL_UNSIGNED_BYTE, 2, 2);
    glClearColor(1, 0, 0, 1);
    OSMesaMakeCurrent(cb, b, GL_UNSIGNED_BYTE, 2, 2);
    glClearColor(0, 1, 0, 1);
    OSMesaMakeCurrent(ca, a, GL_UNSIGNED_BYTE, 2, 2);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    OSMesaMakeCurrent(cb, b, GL_UNSIGNED_BYTE, 2, 2);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    dump("two contexts a", a, 4);
    dump("two contexts b", b, 4);
    OSMesaDestroyContext(ca);
    OSMesaDestroyContext(cb);
}

/* glRect* and its error inside glBegin/glEnd. */
static void rects(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    unsigned char buf[4 * 6 * 6];
    OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 6, 6);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 0.5f, 0);
    glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
    const GLint a[2] = {-1, -1}, b[2] = {0, 0};
    glColor3f(0, 0, 1);
    glRectiv(a, b);
    glBegin(GL_TRIANGLES);
    glRectd(0, 0, 1, 1);
    glEnd();
    printf("rect inside begin/end: 0x%x\n", glGetError());
    printf("rect error after: 0x%x\n", glGetError());
    memset(buf, 0x11, sizeof buf);
    glBegin(GL_POINTS);
    glFinish();
    GLenum inside = glGetError(); /* Mesa: 0 inside Begin/End, the error stays pending */
    glEnd();
    printf("finish inside begin/end: 0x%x then 0x%x\n", inside, glGetError());
    dump("buffer after finish inside begin/end", buf, 8);
    glFinish();
    dump("rects", buf, sizeof buf);
    GLboolean flag = GL_FALSE;
    glEdgeFlagv(&flag);
    GLboolean got = 7;
    glGetBooleanv(GL_EDGE_FLAG, &got);
    printf("edge flag: %d 0x%x\n", got, glGetError());
    OSMesaDestroyContext(c);
}

/* Re-binding a context to a buffer of another type. fixedgl keeps the colour precision of the
 * first binding (8-bit here), so these clear values are ones exact in 8 bits. */
static void retype(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    unsigned char ub[4 * 4];
    float fl[4 * 4];
    unsigned short us[4 * 4];
    OSMesaMakeCurrent(c, ub, GL_UNSIGNED_BYTE, 2, 2);
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    printf("retype ub: %d %d %d %d\n", ub[0], ub[1], ub[2], ub[3]);
    printf("retype float makecurrent: %d\n", OSMesaMakeCurrent(c, fl, GL_FLOAT, 2, 2));
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    printf("retype float: %.6f %.6f %.6f %.6f\n", fl[0], fl[1], fl[2], fl[3]);
    printf("retype ushort makecurrent: %d\n", OSMesaMakeCurrent(c, us, GL_UNSIGNED_SHORT, 2, 2));
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    printf("retype ushort: %d %d %d %d\n", us[0], us[1], us[2], us[3]);
    OSMesaDestroyContext(c);
}

/* Depth/stencil sizes for the requested bits, and what OSMesaGetDepthBuffer reports. */
static void depth_formats(void)
{
    const int d[][2] = {{0, 0}, {16, 0}, {24, 0}, {32, 0}, {24, 8}, {0, 8}, {8, 0}, {16, 8}};
    unsigned char buf[64];
    for (int i = 0; i < 8; i++) {
        OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, d[i][0], d[i][1], 0, NULL);
        OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 4, 4);
        GLint a, b, w, h, bpv;
        void *p;
        glGetIntegerv(GL_DEPTH_BITS, &a);
        glGetIntegerv(GL_STENCIL_BITS, &b);
        GLboolean ok = OSMesaGetDepthBuffer(c, &w, &h, &bpv, &p);
        printf("depth request %d/%d: depth bits %d stencil bits %d getdepthbuffer %d %dx%d bpv %d\n", d[i][0],
               d[i][1], a, b, ok, w, h, bpv);
        OSMesaDestroyContext(c);
    }
}

int main(void)
{
    formats();
    depth_formats();
    retype();
    rects();
    color_clamp();
    two_contexts();
    layout(1, 0);
    layout(0, 0);
    layout(1, 8);

    OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, NULL);
    unsigned char buf[8 * 6 * 4], big[16 * 10 * 4];
    memset(buf, 0xaa, sizeof buf);
    printf("makecurrent 8x6: %d\n", OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 8, 6));
    printf("current is ctx: %d\n", OSMesaGetCurrentContext() == c);
    GLint v;
    const GLint names[] = {OSMESA_WIDTH, OSMESA_HEIGHT, OSMESA_FORMAT, OSMESA_TYPE, OSMESA_ROW_LENGTH,
                           OSMESA_Y_UP, OSMESA_MAX_WIDTH, OSMESA_MAX_HEIGHT};
    for (int i = 0; i < 8; i++) {
        OSMesaGetIntegerv(names[i], &v);
        printf("getintegerv 0x%x: %d\n", names[i], v);
    }
    glClearColor(1, 1, 1, 1);
    glClearDepth(0.5);
    glClearStencil(0xab);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    dump("user buffer before finish", buf, 8);
    unsigned char px[4];
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    dump("readpixels before finish", px, 4);
    glFinish();
    dump("user buffer after finish", buf, 8);

    GLint w, h, bpv, fmt;
    void *p;
    GLboolean ok = OSMesaGetDepthBuffer(c, &w, &h, &bpv, &p);
    printf("depthbuffer: %d %dx%d bpv=%d word0=0x%08x\n", ok, w, h, bpv, ok ? ((unsigned *)p)[0] : 0);
    glClearDepth(0.25);
    glClear(GL_DEPTH_BUFFER_BIT);
    OSMesaGetDepthBuffer(c, &w, &h, &bpv, &p);
    printf("depthbuffer before flush: word0=0x%08x\n", ((unsigned *)p)[0]);
    glFlush();
    OSMesaGetDepthBuffer(c, &w, &h, &bpv, &p);
    printf("depthbuffer after flush: word0=0x%08x\n", ((unsigned *)p)[0]);
    ok = OSMesaGetColorBuffer(c, &w, &h, &fmt, &p);
    printf("colorbuffer: %d %dx%d format=0x%x is user buffer=%d\n", ok, w, h, fmt, p == (void *)buf);

    glViewport(1, 1, 4, 3);
    printf("makecurrent 16x10: %d\n", OSMesaMakeCurrent(c, big, GL_UNSIGNED_BYTE, 16, 10));
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    printf("viewport after resize: %d %d %d %d\n", vp[0], vp[1], vp[2], vp[3]);
    OSMesaGetIntegerv(OSMESA_WIDTH, &v);
    printf("width after resize: %d\n", v);

    printf("error initially: 0x%x\n", glGetError());
    glEnable(0x1234);
    printf("error after glEnable(0x1234): 0x%x\n", glGetError());
    printf("error after read: 0x%x\n", glGetError());
    glBegin(GL_TRIANGLES);
    glEnd();
    glEnd();
    printf("error after extra glEnd: 0x%x\n", glGetError());

    printf("getprocaddress glBegin: %d\n", OSMesaGetProcAddress("glBegin") != NULL);
    printf("!getprocaddress glBegin is &glBegin: %d\n", OSMesaGetProcAddress("glBegin") == (OSMESAproc)glBegin);
    printf("getprocaddress OSMesaMakeCurrent: %d\n",
           OSMesaGetProcAddress("OSMesaMakeCurrent") == (OSMESAproc)OSMesaMakeCurrent);
    printf("getprocaddress glDrawRangeElements: %d\n", OSMesaGetProcAddress("glDrawRangeElements") != NULL);
    printf("!getprocaddress glBogusFunctionXYZ: %d\n", OSMesaGetProcAddress("glBogusFunctionXYZ") != NULL);
    printf("!vendor: %s\n!renderer: %s\n!version: %s\n", glGetString(GL_VENDOR), glGetString(GL_RENDERER),
           glGetString(GL_VERSION));
    int null_string = glGetString(0x1234) == NULL;
    printf("getstring bad enum: %d 0x%x\n", null_string, glGetError());

    printf("makecurrent w=0: %d\n", OSMesaMakeCurrent(c, big, GL_UNSIGNED_BYTE, 0, 10));
    printf("makecurrent NULL buffer: %d\n", OSMesaMakeCurrent(c, NULL, GL_UNSIGNED_BYTE, 4, 4));
    printf("release: %d\n", OSMesaMakeCurrent(NULL, NULL, 0, 0, 0));
    printf("current after release is NULL: %d\n", OSMesaGetCurrentContext() == NULL);
    glClear(GL_COLOR_BUFFER_BIT); /* no current context: a no-op */
    printf("error with no context: 0x%x\n", glGetError());
    printf("createcontext bad format: %d\n", OSMesaCreateContext(0x1234, NULL) == NULL);
    const int bad[] = {0x9999, 1, 0};
    printf("createcontextattribs bad attribute: %d\n", OSMesaCreateContextAttribs(bad, NULL) == NULL);
    const int neg[] = {OSMESA_DEPTH_BITS, -1, 0};
    printf("createcontextattribs negative depth: %d\n", OSMesaCreateContextAttribs(neg, NULL) == NULL);
    OSMesaDestroyContext(c);
    return 0;
}
