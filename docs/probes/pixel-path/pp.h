/* Shared helpers for the pixel-path probes (Mesa 22.3.6 OSMesa, llvmpipe).
 * Build any probe: gcc -O1 -o X X.c -lOSMesa -lGLU -lGL -lm ; run with LP_NUM_THREADS=0 */
#ifndef PP_H
#define PP_H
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
static void ctx_open(int w, int h) { ctx_open_ext(w, h, 24, 8, 16); }
static void ctx_close(void) { OSMesaDestroyContext(g_ctx); free(g_buf); }

/* raw readback helpers: glReadPixels itself applies pixel transfer (scale/bias, maps, index shift),
 * so these save GL_PIXEL_MODE_BIT, reset the transfer state, read, and restore. */
static void raw_begin(void) {
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glPixelTransferf(GL_RED_SCALE, 1); glPixelTransferf(GL_GREEN_SCALE, 1); glPixelTransferf(GL_BLUE_SCALE, 1); glPixelTransferf(GL_ALPHA_SCALE, 1);
    glPixelTransferf(GL_RED_BIAS, 0); glPixelTransferf(GL_GREEN_BIAS, 0); glPixelTransferf(GL_BLUE_BIAS, 0); glPixelTransferf(GL_ALPHA_BIAS, 0);
    glPixelTransferf(GL_DEPTH_SCALE, 1); glPixelTransferf(GL_DEPTH_BIAS, 0); glPixelTransferi(GL_MAP_COLOR, 0); glPixelTransferi(GL_MAP_STENCIL, 0);
    glPixelTransferi(GL_INDEX_SHIFT, 0); glPixelTransferi(GL_INDEX_OFFSET, 0);
}
static void raw_end(void) { glPopAttrib(); }
/* read one RGBA8 pixel through glReadPixels (GL window coords) */
static void rd(int x, int y, unsigned char *p) { raw_begin(); glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p); raw_end(); }
static unsigned rd32(int x, int y) { unsigned char p[4]; rd(x, y, p); return p[0] | p[1] << 8 | p[2] << 16 | (unsigned)p[3] << 24; }
static GLuint rdz(int x, int y) { GLuint z; raw_begin(); glReadPixels(x, y, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z); raw_end(); return z >> 8; }
static int rds(int x, int y) { GLubyte s; raw_begin(); glReadPixels(x, y, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s); raw_end(); return s; }
static GLenum err(void) { GLenum e = glGetError(), f; while ((f = glGetError())) ; return e; }
static const char *en(GLenum e) {
    switch (e) { case 0: return "NO_ERROR"; case GL_INVALID_ENUM: return "INVALID_ENUM";
    case GL_INVALID_VALUE: return "INVALID_VALUE"; case GL_INVALID_OPERATION: return "INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "STACK_OVERFLOW"; case GL_STACK_UNDERFLOW: return "STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "OUT_OF_MEMORY"; default: { static char b[16]; sprintf(b, "0x%04x", e); return b; } }
}
static void clear_all(void) {
    glClearColor(0, 0, 0, 0); glClearDepth(1); glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}
/* window-coordinate orthographic setup: object (x,y) = window (x,y) */
static void ortho_window(void) {
    glViewport(0, 0, g_w, g_h);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, g_w, 0, g_h, -1, 1);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
}
/* print the covered region (pixels != background) as ASCII, top row first */
static void dump_rect(int x0, int y0, int w, int h, unsigned bg) {
    for (int y = y0 + h - 1; y >= y0; y--) {
        printf("  y=%3d ", y);
        for (int x = x0; x < x0 + w; x++) putchar(rd32(x, y) != bg ? '#' : '.');
        putchar('\n');
    }
}
static unsigned fbits(float f) { unsigned u; memcpy(&u, &f, 4); return u; }
#endif
