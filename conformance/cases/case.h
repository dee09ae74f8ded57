/* Shared harness for conformance cases. Each case is one C program against plain GL 1.x +
 * OSMesa. It is run twice, once on Mesa's libOSMesa and once on fixedgl's drop-in
 * (LD_LIBRARY_PATH), and the runner compares what the two runs produced:
 *   - the image written by case_finish() to the path in argv[1] (binary PAM, RGBA, top row first)
 *   - everything the program prints on stdout (compared as text)
 *
 * Usage in a case:
 *   #include "case.h"
 *   int main(int argc, char **argv) {
 *       case_begin(argc, argv, 64, 64);       // RGBA8 context, depth 24, stencil 8, viewport 64x64
 *       ... GL calls; printf() anything that must match as text ...
 *       return case_finish();                 // glFinish, prints pending GL errors, writes the image
 *   }
 * Build: cc -O1 -I conformance/cases x.c -lOSMesa -lGLU -lGL -lm
 *
 * The first line of every case is a comment citing its clause: a C comment starting "clause:".
 * A case may declare a pixel budget, only where mesa-behaviour.md shows why, on a comment line starting
 * "budget: N pixels:" followed by the reason (which must cite mesa-behaviour.md).
 * The runner reads both. The renderer string goes to a side file (case_info), never to stdout.
 */
#ifndef FIXEDGL_CASE_H
#define FIXEDGL_CASE_H
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1 /* glProvokingVertex, glClampColor: GL 3.x entry points Mesa exports */
#endif
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static OSMesaContext case_ctx;
static unsigned char *case_buf;
static int case_w, case_h;
static const char *case_out;

/* Prints every pending GL error, tagged with `where`, so that errors are compared as text. */
static void case_errors(const char *where) {
    GLenum e;
    while ((e = glGetError()) != GL_NO_ERROR) printf("error after %s: 0x%04x\n", where, e);
}

/* Writes GL_RENDERER and GL_VERSION of the current context to the file named by $CASE_INFO_FILE (if set),
 * so the runner can record which renderer produced an image. Never prints to stdout. Cases that create
 * their own contexts call it once after their first OSMesaMakeCurrent. */
static void case_info(void) {
    const char *path = getenv("CASE_INFO_FILE");
    if (!path) return;
    FILE *f = fopen(path, "w");
    if (!f) return;
    const char *r = (const char *)glGetString(GL_RENDERER);
    const char *v = (const char *)glGetString(GL_VERSION);
    fprintf(f, "renderer=%s\nversion=%s\n", r ? r : "(null)", v ? v : "(null)");
    fclose(f);
}

/* Creates a w×h RGBA/GL_UNSIGNED_BYTE context with 24-bit depth and 8-bit stencil. */
static void case_begin_ext(int argc, char **argv, int w, int h, GLint depth, GLint stencil) {
    case_out = argc > 1 ? argv[1] : NULL;
    case_w = w;
    case_h = h;
    case_ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, 0, NULL);
    if (!case_ctx) { fprintf(stderr, "OSMesaCreateContextExt failed\n"); exit(2); }
    case_buf = calloc((size_t)w * h, 4);
    if (!OSMesaMakeCurrent(case_ctx, case_buf, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "OSMesaMakeCurrent failed\n");
        exit(2);
    }
    case_info();
}
static void case_begin(int argc, char **argv, int w, int h) { case_begin_ext(argc, argv, w, h, 24, 8); }

/* Writes the w×h RGBA8 buffer `rgba` (bottom row first, as OSMesa's default Y_UP) as PAM. */
static void case_write_pam(const char *path, const unsigned char *rgba, int w, int h) {
    FILE *f = fopen(path, "wb");
    if (!f) { fprintf(stderr, "cannot write %s\n", path); exit(2); }
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", w, h);
    for (int y = h - 1; y >= 0; y--) fwrite(rgba + (size_t)y * w * 4, 4, (size_t)w, f);
    fclose(f);
}

/* glFinish, report errors, write the colour buffer to argv[1] (if given), destroy the context. */
static int case_finish(void) {
    glFinish();
    case_errors("finish");
    if (case_out) case_write_pam(case_out, case_buf, case_w, case_h);
    OSMesaDestroyContext(case_ctx);
    free(case_buf);
    return 0;
}

/* Text-output helpers: fixed formatting so both implementations print comparable text. */
static void case_print4f(const char *what, const GLfloat *v) {
    printf("%s: %.6g %.6g %.6g %.6g\n", what, v[0], v[1], v[2], v[3]);
}
static void case_print4i(const char *what, const GLint *v) {
    printf("%s: %d %d %d %d\n", what, v[0], v[1], v[2], v[3]);
}

/* Projection glOrtho(0,w,0,h,-1,1) and identity modelview for the case's size: object x,y = window x,y. */
static void case_window_ortho(void) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, case_w, 0, case_h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* Prints the RGBA8 value of window pixel (x,y) read back with glReadPixels. */
static void case_print_pixel(int x, int y) {
    GLubyte p[4];
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    printf("pixel %d,%d: %u %u %u %u\n", x, y, p[0], p[1], p[2], p[3]);
}

/* Prints the 4x4 matrix `name` (column-major, as glGetFloatv returns it) one column per line. */
static void case_print_matrix(const char *what, GLenum name) {
    GLfloat m[16];
    glGetFloatv(name, m);
    for (int c = 0; c < 4; c++) {
        char label[96];
        snprintf(label, sizeof label, "%s col%d", what, c);
        case_print4f(label, m + 4 * c);
    }
}
#endif
