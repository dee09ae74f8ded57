/* Shared by fuzz/runner.c and the minimized reproducers: the OSMesa context, the memory areas every
 * client pointer points into, the seeded value generators and the output format. */
#ifndef FUZZ_HARNESS_H
#define FUZZ_HARNESS_H
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

#define FB_W 32
#define FB_H 32
/* IN: read-only pattern (vertex arrays, images); ZERO: all zero (indices, buffer data, so no index
 * read from memory can leave the arrays); OUT: outputs; OUTK: feedback/selection buffers.
 * Sizes bound every read or write a call with bounded sizes (<= 64) and pixel-store values can make. */
#define AREA_SIZE (96u << 20)
static unsigned char *IN, *ZERO, *OUT, *OUTK;
#define OUT_HASHED (64u << 10)
static GLubyte fb_color[FB_W * FB_H * 4];
static OSMesaContext fz_ctx;
static FILE *fz_out;

static uint64_t fz_rng;
static uint64_t splitmix64(uint64_t *s)
{
    uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

static uint32_t fnv(const void *p, size_t n, uint32_t h)
{
    const unsigned char *b = p;
    for (size_t i = 0; i < n; i++) h = (h ^ b[i]) * 16777619u;
    return h;
}

#ifndef MAP_FIXED_NOREPLACE
#define MAP_FIXED_NOREPLACE 0x100000
#endif
/* Fixed addresses, so that pointers read back (glGetPointerv) are equal in both processes. */
static unsigned char *fz_area(int i)
{
    void *want = (void *)(uintptr_t)(0x3F0000000000ull + (uint64_t)i * 0x10000000ull);
    void *p = mmap(want, AREA_SIZE, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_FIXED_NOREPLACE, -1, 0);
    if (p == MAP_FAILED || p != want) { perror("mmap at a fixed address"); exit(3); }
    return p;
}

/* A pointer written by glGetPointerv/glGetBufferPointerv that is not in an area (a mapped buffer's
 * storage) is replaced by 1, so that only its being non-null is compared. */
static int in_areas(uintptr_t v)
{
    return v >= 0x3F0000000000ull && v < 0x3F0000000000ull + 4 * 0x10000000ull;
}
static void fix_ptr_out(void)
{
    uintptr_t v;
    memcpy(&v, OUT, sizeof v);
    if (v && v != (uintptr_t)0xA5A5A5A5A5A5A5A5ull && !in_areas(v)) {
        v = 1;
        memcpy(OUT, &v, sizeof v);
    }
}

static void fz_setup(void)
{
    IN = fz_area(0); ZERO = fz_area(1); OUT = fz_area(2); OUTK = fz_area(3);
    /* IN: 256 KiB of floats in [-1.5, 1.5], then bytes of a fixed sequence. */
    uint64_t s = 12345;
    float *f = (float *)IN;
    for (int i = 0; i < (256 << 10) / 4; i++) f[i] = (float)((splitmix64(&s) >> 40) / (double)(1 << 24) * 3.0 - 1.5);
    for (unsigned i = 256u << 10; i < (2u << 20); i++) IN[i] = (unsigned char)splitmix64(&s);
    mprotect(IN, AREA_SIZE, PROT_READ);
    mprotect(ZERO, AREA_SIZE, PROT_READ);
    fz_ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
    if (!fz_ctx || !OSMesaMakeCurrent(fz_ctx, fb_color, GL_UNSIGNED_BYTE, FB_W, FB_H)) {
        fprintf(stderr, "no OSMesa context\n");
        exit(3);
    }
}

static void out_prefill(void) { memset(OUT, 0xA5, OUT_HASHED); }

/* ---- output ---- */
static void pr_str(const char *s) { fputs(s, fz_out); }
static void pr_hex(unsigned v) { fprintf(fz_out, "0x%x", v); }
static void pr_int(long long v)
{
    if (v == INT32_MIN) fputs("INT_MIN", fz_out); else fprintf(fz_out, "%lld", v);
}
static void pr_uint(unsigned v) { fprintf(fz_out, "%uu", v); }
static void pr_double(double d)
{
    if (isnan(d)) fputs("NAN", fz_out);
    else if (isinf(d)) fputs(d > 0 ? "INFINITY" : "-INFINITY", fz_out);
    else fprintf(fz_out, "%a", d);
}
static void pr_float(float f) { pr_double((double)f); }
static void pr_ptr_in_area(const void *p)
{
    const unsigned char *b = p;
    if (!p) fputs("NULL", fz_out);
    else if (b >= IN && b < IN + AREA_SIZE) fprintf(fz_out, "(IN + %ld)", (long)(b - IN));
    else if (b >= ZERO && b < ZERO + AREA_SIZE) fprintf(fz_out, "(ZERO + %ld)", (long)(b - ZERO));
    else if (b >= OUT && b < OUT + AREA_SIZE) fprintf(fz_out, "(OUT + %ld)", (long)(b - OUT));
    else if (b >= OUTK && b < OUTK + AREA_SIZE) fprintf(fz_out, "(OUTK + %ld)", (long)(b - OUTK));
    else if ((uintptr_t)p < 0x10000000) fprintf(fz_out, "(void *)%lu", (unsigned long)(uintptr_t)p);
    else fputs("PTR", fz_out);
}
static void pr_in_ptr(const void *p) { pr_ptr_in_area(p); }

static long fz_index;
static void pr_begin(const char *name) { fprintf(fz_out, "%ld\t%s(", fz_index, name); }
static void pr_call_end(void) { fputs(")", fz_out); fflush(fz_out); }
static void pr_skipped(void) { fputs("\tskip\n", fz_out); }
static void pr_ret_none(void) { fputs("\t-", fz_out); }
static void pr_ret_int(long long r) { fprintf(fz_out, "\t%lld", r); }
static void pr_ret_ptr(const void *p) { fputc('\t', fz_out); pr_ptr_in_area(p); }
static void pr_outhash(int hashed)
{
    GLenum e = glGetError();
    fprintf(fz_out, "\t0x%x", e);
    if (hashed) fprintf(fz_out, "\t%08x\n", fnv(OUTK, 1 << 12, fnv(OUT, OUT_HASHED, 2166136261u)));
    else fputs("\t-\n", fz_out);
}
#endif
