/* Helpers for the pixel-path cases (rp_*, bitmap_*, drawpixels_*, readpixels_*, copypixels_*,
 * pixelstate_*, accum_*, feedback_*, select_*, font_*): raw read-backs that do not depend on the
 * pixel transfer state, printing, a deterministic generator. docs/mesa-findings.md "Pixel path". */
#ifndef FIXEDGL_PIXEL_H
#define FIXEDGL_PIXEL_H
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include "case.h"
#include <stdint.h>

/* glReadPixels applies pixel transfer itself: these reads save GL_PIXEL_MODE_BIT and the pack
 * state, reset both, read, and restore. */
static void px_raw_begin(void) {
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_PACK_ALIGNMENT, 1); glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0); glPixelStorei(GL_PACK_SKIP_PIXELS, 0); glPixelStorei(GL_PACK_SWAP_BYTES, 0);
    glPixelTransferf(GL_RED_SCALE, 1); glPixelTransferf(GL_GREEN_SCALE, 1); glPixelTransferf(GL_BLUE_SCALE, 1);
    glPixelTransferf(GL_ALPHA_SCALE, 1); glPixelTransferf(GL_RED_BIAS, 0); glPixelTransferf(GL_GREEN_BIAS, 0);
    glPixelTransferf(GL_BLUE_BIAS, 0); glPixelTransferf(GL_ALPHA_BIAS, 0); glPixelTransferf(GL_DEPTH_SCALE, 1);
    glPixelTransferf(GL_DEPTH_BIAS, 0); glPixelTransferi(GL_MAP_COLOR, 0); glPixelTransferi(GL_MAP_STENCIL, 0);
    glPixelTransferi(GL_INDEX_SHIFT, 0); glPixelTransferi(GL_INDEX_OFFSET, 0);
    glReadBuffer(GL_FRONT);
}
static void px_raw_end(void) { glPopClientAttrib(); glPopAttrib(); }

/* RGBA8 of window pixel (x, y). */
static void px_rgba(int x, int y, GLubyte *p) { px_raw_begin(); glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p); px_raw_end(); }
static unsigned px_u32(int x, int y) { GLubyte p[4]; px_rgba(x, y, p); return p[0] | p[1] << 8 | p[2] << 16 | (unsigned)p[3] << 24; }
/* The stored depth (24-bit buffers: the integer read shifted back). */
static unsigned px_depth(int x, int y) { GLuint z; px_raw_begin(); glReadPixels(x, y, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z); px_raw_end(); return z >> 8; }
static unsigned px_stencil(int x, int y) { GLubyte s; px_raw_begin(); glReadPixels(x, y, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s); px_raw_end(); return s; }

static void px_print_rgba(const char *what, int x, int y) {
    GLubyte p[4]; px_rgba(x, y, p);
    printf("%s (%d,%d): %u %u %u %u\n", what, x, y, p[0], p[1], p[2], p[3]);
}

/* Prints a window rectangle as characters, top row first: '.' for `bg`, else a letter per
 * distinct colour in order of appearance. */
static void px_dump(const char *what, int x0, int y0, int w, int h, unsigned bg) {
    unsigned seen[26]; int ns = 0;
    printf("%s\n", what);
    for (int y = y0 + h - 1; y >= y0; y--) {
        printf("  %3d ", y);
        for (int x = x0; x < x0 + w; x++) {
            unsigned c = px_u32(x, y); char ch = '.';
            if (c != bg) {
                int k = 0; while (k < ns && seen[k] != c) k++;
                if (k == ns && ns < 26) seen[ns++] = c;
                ch = k < 26 ? (char)('A' + k) : '?';
            }
            putchar(ch);
        }
        putchar('\n');
    }
    for (int k = 0; k < ns; k++) printf("  %c = %08x\n", 'A' + k, seen[k]);
}

/* Clears colour, depth and stencil to (0,0,0,0), 1, 0. */
static void px_clear(void) {
    glClearColor(0, 0, 0, 0); glClearDepth(1); glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

/* glGetError tagged, printed as a name. */
static const char *px_err_name(GLenum e) {
    switch (e) {
    case GL_NO_ERROR: return "NO_ERROR"; case GL_INVALID_ENUM: return "INVALID_ENUM"; case GL_INVALID_VALUE: return "INVALID_VALUE";
    case GL_INVALID_OPERATION: return "INVALID_OPERATION"; case GL_STACK_OVERFLOW: return "STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "STACK_UNDERFLOW"; case GL_OUT_OF_MEMORY: return "OUT_OF_MEMORY";
    default: { static char b[16]; snprintf(b, sizeof b, "0x%04x", e); return b; }
    }
}
static void px_err(const char *what) {
    GLenum e = glGetError(), f;
    while ((f = glGetError()) != GL_NO_ERROR) ;
    printf("%s: %s\n", what, px_err_name(e));
}

/* The raster position and its attributes. */
static void px_print_raster(const char *what) {
    GLfloat p[4], c[4], s[4], t[4], d; GLboolean v; GLint ip[4];
    glGetFloatv(GL_CURRENT_RASTER_POSITION, p); glGetFloatv(GL_CURRENT_RASTER_COLOR, c);
    glGetFloatv(0x845F /* GL_CURRENT_RASTER_SECONDARY_COLOR */, s);
    glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, t); glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &d);
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &v); glGetIntegerv(GL_CURRENT_RASTER_POSITION, ip);
    printf("%s: valid %d pos %.9g %.9g %.9g %.9g (int %d %d %d %d)\n", what, v, p[0], p[1], p[2], p[3], ip[0], ip[1], ip[2], ip[3]);
    printf("  colour %.9g %.9g %.9g %.9g secondary %.9g %.9g %.9g %.9g\n", c[0], c[1], c[2], c[3], s[0], s[1], s[2], s[3]);
    printf("  texcoord %.9g %.9g %.9g %.9g distance %.9g\n", t[0], t[1], t[2], t[3], d);
}

/* A deterministic generator (xorshift32). */
static uint32_t px_seed = 2463534242u;
static uint32_t px_rand(void) { px_seed ^= px_seed << 13; px_seed ^= px_seed >> 17; px_seed ^= px_seed << 5; return px_seed; }
static float px_frand(float a, float b) { return a + (b - a) * (float)(px_rand() >> 8) * (1.0f / 16777216.0f); }

/* FNV-1a of bytes, to print large read-backs compactly. */
static uint32_t px_fnv(const void *p, size_t n) {
    const unsigned char *b = p; uint32_t h = 2166136261u;
    for (size_t i = 0; i < n; i++) { h ^= b[i]; h *= 16777619u; }
    return h;
}

/* Window coordinates = object coordinates for the case's size. */
static void px_ortho(void) {
    glViewport(0, 0, case_w, case_h);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, case_w, 0, case_h, -1, 1);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
}
/* FNV-1a of a raw read-back of window rectangle (x, y, w, h): colour as RGBA8, depth as the
 * stored value (GL_UNSIGNED_INT), stencil as bytes. */
static void px_hash(const char *what, GLenum format, int x, int y, int w, int h) {
    size_t n = (size_t)w * h * 4;
    unsigned char *b = calloc(n ? n : 1, 1);
    px_raw_begin();
    if (format == GL_DEPTH_COMPONENT) glReadPixels(x, y, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, b);
    else if (format == GL_STENCIL_INDEX) { glReadPixels(x, y, w, h, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, b); n /= 4; }
    else glReadPixels(x, y, w, h, GL_RGBA, GL_UNSIGNED_BYTE, b);
    px_raw_end();
    printf("%s: fnv %08x\n", what, px_fnv(b, n));
    free(b);
}

/* `n` generated bytes. */
static void px_fill(void *p, size_t n) { unsigned char *b = p; for (size_t i = 0; i < n; i++) b[i] = (unsigned char)(px_rand() >> 24); }

/* case_begin with an accumulation buffer of `accum` bits per channel (0: none). */
static void px_begin_accum(int argc, char **argv, int w, int h, GLint accum) {
    case_out = argc > 1 ? argv[1] : NULL;
    case_w = w; case_h = h;
    case_ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, accum, NULL);
    if (!case_ctx) { fprintf(stderr, "OSMesaCreateContextExt failed\n"); exit(2); }
    case_buf = calloc((size_t)w * h, 4);
    if (!OSMesaMakeCurrent(case_ctx, case_buf, GL_UNSIGNED_BYTE, w, h)) { fprintf(stderr, "OSMesaMakeCurrent failed\n"); exit(2); }
    case_info();
}
/* Feedback and selection: a 4096-entry buffer each, a decoder printing tokens and values. */
static GLfloat px_fb[4096];
static GLuint px_sb[4096];
static int px_fb_vsize;
static void px_feedback(GLenum type) {
    px_fb_vsize = type == GL_2D ? 2 : type == GL_3D ? 3 : type == GL_3D_COLOR ? 7 : type == GL_3D_COLOR_TEXTURE ? 11 : 12;
    glFeedbackBuffer(4096, type, px_fb); glRenderMode(GL_FEEDBACK);
}
static void px_fb_dump(const char *what, GLint n) {
    printf("%s: %d values\n", what, n);
    int i = 0;
    while (i < n && i < 4096) {
        float t = px_fb[i++];
        int nv = 1;
        if (t == GL_POINT_TOKEN) printf("  POINT");
        else if (t == GL_LINE_TOKEN) { printf("  LINE"); nv = 2; }
        else if (t == GL_LINE_RESET_TOKEN) { printf("  LINE_RESET"); nv = 2; }
        else if (t == GL_POLYGON_TOKEN) { nv = (int)px_fb[i++]; printf("  POLYGON n=%d", nv); }
        else if (t == GL_BITMAP_TOKEN) printf("  BITMAP");
        else if (t == GL_DRAW_PIXEL_TOKEN) printf("  DRAW_PIXEL");
        else if (t == GL_COPY_PIXEL_TOKEN) printf("  COPY_PIXEL");
        else if (t == GL_PASS_THROUGH_TOKEN) { printf("  PASS_THROUGH %.9g\n", px_fb[i++]); continue; }
        else { printf("  ?%.9g\n", t); continue; }
        printf("\n");
        for (int v = 0; v < nv && i < n; v++) {
            printf("    v:");
            for (int k = 0; k < px_fb_vsize && i < n; k++) printf(" %.9g", px_fb[i++]);
            printf("\n");
        }
    }
}
static void px_select(void) { glSelectBuffer(4096, px_sb); glRenderMode(GL_SELECT); glInitNames(); }
static void px_sel_dump(const char *what, GLint hits) {
    printf("%s: %d hits\n", what, hits);
    int i = 0;
    for (int h = 0; h < hits && i < 4096; h++) {
        GLuint n = px_sb[i++]; GLuint z1 = px_sb[i++], z2 = px_sb[i++];
        printf("  names %u zmin 0x%08x zmax 0x%08x :", n, z1, z2);
        for (GLuint k = 0; k < n; k++) printf(" %u", px_sb[i++]);
        printf("\n");
    }
}
#endif
