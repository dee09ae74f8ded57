/* Shared helpers for the misc probes (Mesa 22.3.6 OSMesa, llvmpipe).
 * Build: gcc -O1 -o X X.c -lOSMesa -lGLU -lGL -lm ; run with LP_NUM_THREADS=0 (run.sh). */
#ifndef PR_H
#define PR_H
#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <stdint.h>

static OSMesaContext g_ctx;
static unsigned char *g_buf;
static int g_w, g_h;

static void ctx_open_ext(int w, int h, int depth, int stencil, int accum) {
    g_ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, accum, NULL);
    if (!g_ctx) { fprintf(stderr, "OSMesaCreateContextExt failed\n"); exit(1); }
    g_buf = calloc((size_t)w * h, 4);
    g_w = w; g_h = h;
    if (!OSMesaMakeCurrent(g_ctx, g_buf, GL_UNSIGNED_BYTE, w, h)) { fprintf(stderr, "MakeCurrent failed\n"); exit(1); }
}
static void ctx_open(int w, int h) { ctx_open_ext(w, h, 24, 8, 0); }

/* Prints and clears every pending error. */
static void err(const char *tag) {
    GLenum e; int any = 0;
    while ((e = glGetError()) != GL_NO_ERROR) { printf("%s: error 0x%04x\n", tag, e); any = 1; }
    if (!any) printf("%s: no error\n", tag);
}
static void clear_errors(void) { while (glGetError() != GL_NO_ERROR) {} }

/* Pixels differing from (0,0,0,0) in the colour buffer after glFinish. */
static int lit(void) {
    glFinish();
    int n = 0;
    for (int i = 0; i < g_w * g_h; i++) n += g_buf[4 * i] | g_buf[4 * i + 1] | g_buf[4 * i + 2] ? 1 : 0;
    return n;
}
static unsigned px(int x, int y) {
    glFinish();
    unsigned char *p = g_buf + 4 * (y * g_w + x);
    return (unsigned)p[0] << 24 | p[1] << 16 | p[2] << 8 | p[3];
}
static void clear(void) { glClearColor(0, 0, 0, 0); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT); }
static void ortho(void) {
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, g_w, 0, g_h, -1, 1);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
}
#endif
