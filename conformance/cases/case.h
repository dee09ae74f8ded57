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
 */
#ifndef FIXEDGL_CASE_H
#define FIXEDGL_CASE_H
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
#endif
