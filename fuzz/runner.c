/* Differential fuzzer's stream runner: `runner SEED NCALLS [KEEP]` generates the seeded stream of
 * GL calls (fuzz/calls.c), runs it on the current OSMesa context and prints one line per call:
 * index, call as C text, return value, glGetError() and a hash of the output area. KEEP, a file of
 * call indices, runs only those calls (the others are generated but skipped) for minimization.
 * The end: an epilogue (glEnd, glEndList, glFinish), glGet values of fixed pnames, image hashes. */
#include "harness.h"

static int st_in_begin, st_compiling, st_list_entries;

/* ---- value generators ---- */
static uint64_t g_u64(void) { return splitmix64(&fz_rng); }
static uint32_t g_below(uint32_t n) { return (uint32_t)(g_u64() % n); }
#include "calls_pools.h"

static GLenum g_enum(const GLenum *pool, size_t n)
{
    uint32_t r = g_below(100);
    if (r < 72) return pool[g_below((uint32_t)n)];
    if (r < 87) return pool_all[g_below(NPOOL(pool_all))];
    static const GLenum bad[] = {0, 1, 0xFFFFFFFFu, 0x7FFFFFFFu, 0x1234, 0x8000, 0xFFFF, 0x10000};
    if (r < 95) return bad[g_below(8)];
    return (GLenum)g_u64();
}

static long long g_int(int bounded, int enumish)
{
    uint32_t r = g_below(100);
    if (enumish == 1 && r < 40) return (long long)pool_values[g_below(NPOOL(pool_values))];
    if (enumish == 2 && r < 55) return (long long)pool_internalformat[g_below(NPOOL(pool_internalformat))];
    if (enumish == 2 && r < 65) return 1 + g_below(4);
    r = g_below(100);
    if (bounded) {
        static const int pick[] = {0, 1, 2, 3, 4, 8, 16, 32, 64, -1, -2, 5, 7, 17, 33, 63};
        if (r < 50) return g_below(9);
        if (r < 80) return pick[g_below(16)];
        if (r < 95) return g_below(65);
        return -(long long)g_below(100) - 1;
    }
    static const long long edge[] = {INT32_MIN, INT32_MAX, -1, 0, 1, 65535, 65536, 1 << 24, 255, 256, -65536};
    if (r < 55) return (long long)g_below(75) - 10;
    if (r < 80) return edge[g_below(11)];
    return (int32_t)g_u64();
}

static long long g_del_range(void)
{
    static const long long big[] = {65536, 1 << 20, -1, INT32_MIN, 1000};
    return g_below(8) == 0 ? big[g_below(5)] : g_int(1, 0);
}

static long long g_small_int(int bits, int is_signed)
{
    uint32_t r = g_below(100);
    long long lo = is_signed ? -(1ll << (bits - 1)) : 0, hi = is_signed ? (1ll << (bits - 1)) - 1 : (1ll << bits) - 1;
    if (r < 20) return lo;
    if (r < 40) return hi;
    if (r < 60) return (long long)g_below(5) - (is_signed ? 2 : 0);
    return lo + (long long)(g_u64() % (uint64_t)(hi - lo + 1));
}

static GLuint g_listname(void)
{
    uint32_t r = g_below(100);
    if (r < 72) return 1 + g_below(8);
    if (r < 82) return 0;
    if (r < 90) return 9 + g_below(32);
    static const GLuint edge[] = {0xFFFFFFFFu, 0x7FFFFFFFu, 0xFFFFFFF0u, 0x80000000u};
    return edge[g_below(4)];
}

static GLuint g_name(void)
{
    uint32_t r = g_below(100);
    if (r < 75) return g_below(9);
    if (r < 92) return 9 + g_below(100);
    return (GLuint)g_u64();
}

static double g_double(int bounded, int paramish)
{
    uint32_t r = g_below(100);
    if (paramish && r < 30) return (double)pool_values[g_below(NPOOL(pool_values))];
    r = g_below(100);
    double u = (double)(g_u64() >> 11) / 9007199254740992.0;
    if (bounded) {
        static const double pick[] = {-1, 0, 0.5, 1, 2, 4, 8, 16, 64, 3, 1.5, -0.5};
        if (r < 60) return pick[g_below(12)];
        if (r < 95) return u;
        return NAN;
    }
    static const double edge[] = {0.0, -0.0, 1, -1, NAN, INFINITY, -INFINITY, 1e38, -1e38, 1e-40, 1e300,
                                  -1e300, 5e-324, 255, 65535, 1e10, 0.5, 2, 90, -90, 3.4028235e38, 1e-45};
    if (r < 40) return u * 2 - 1;
    if (r < 55) return (double)((int)g_below(21) - 10);
    if (r < 92) return edge[g_below(22)];
    return u * 200 - 100;
}

static GLboolean g_bool(void)
{
    static const GLboolean v[] = {0, 1, 1, 0, 2, 255, 7, 1};
    return v[g_below(8)];
}

static GLbitfield g_mask(void)
{
    uint32_t r = g_below(100);
    if (r < 55) {
        GLbitfield m = 0;
        int k = 1 + (int)g_below(3);
        for (int i = 0; i < k; i++) m |= pool_bits[g_below(NPOOL(pool_bits))];
        return m;
    }
    if (r < 70) return GL_ALL_ATTRIB_BITS;
    if (r < 80) return 0xFFFFFFFFu;
    if (r < 85) return 0;
    return (GLbitfield)g_u64();
}

enum { ARR_F, ARR_D, ARR_I, ARR_U, ARR_S, ARR_US, ARR_B, ARR_UB, ARR_Z };
static union { double d[64]; float f[64]; GLint i[64]; GLuint u[64]; GLshort s[64]; GLushort us[64];
               GLbyte b[64]; GLubyte ub[64]; } argbufs[4];
static int argbuf_next;
static int clamp_n(long long n) { return n < 1 ? 1 : n > 64 ? 64 : (int)n; }

static const void *g_array(int kind, long long n, int bounded, int names, int paramish)
{
    int cnt = clamp_n(n);
    void *b = &argbufs[argbuf_next++ & 3];
    for (int k = 0; k < cnt; k++) {
        switch (kind) {
        case ARR_F: ((float *)b)[k] = (float)g_double(bounded, paramish); break;
        case ARR_D: ((double *)b)[k] = g_double(bounded, paramish); break;
        case ARR_I: ((GLint *)b)[k] = (GLint)(names ? (long long)g_name() : g_int(bounded, paramish)); break;
        case ARR_U: ((GLuint *)b)[k] = names ? g_name() : (GLuint)g_int(bounded, paramish); break;
        case ARR_S: ((GLshort *)b)[k] = (GLshort)g_small_int(16, 1); break;
        case ARR_US: ((GLushort *)b)[k] = (GLushort)g_small_int(16, 0); break;
        case ARR_B: ((GLbyte *)b)[k] = (GLbyte)g_small_int(8, 1); break;
        case ARR_UB: ((GLubyte *)b)[k] = (GLubyte)g_small_int(8, 0); break;
        case ARR_Z: ((GLboolean *)b)[k] = g_bool(); break;
        }
    }
    return b;
}

static void pr_array(int kind, const char *ctype, const void *b, long long n)
{
    int cnt = clamp_n(n);
    fprintf(fz_out, "(const %s[]){", ctype);
    for (int k = 0; k < cnt; k++) {
        if (k) fputs(", ", fz_out);
        switch (kind) {
        case ARR_F: pr_float(((const float *)b)[k]); break;
        case ARR_D: pr_double(((const double *)b)[k]); break;
        case ARR_I: pr_int(((const GLint *)b)[k]); break;
        case ARR_U: pr_uint(((const GLuint *)b)[k]); break;
        case ARR_S: pr_int(((const GLshort *)b)[k]); break;
        case ARR_US: pr_int(((const GLushort *)b)[k]); break;
        case ARR_B: pr_int(((const GLbyte *)b)[k]); break;
        case ARR_UB: case ARR_Z: pr_int(((const GLubyte *)b)[k]); break;
        }
    }
    fputs("}", fz_out);
}

static const void *g_array_ptr(void)
{
    uint32_t r = g_below(100);
    if (r < 80) return IN + 4 * g_below(64);
    if (r < 90) return IN + (256u << 10) + g_below(64);
    return ZERO + g_below(16);
}
static const void *g_zero_ptr(void)
{
    static const int off[] = {0, 0, 1, 2, 4, 8, 64, 3};
    return ZERO + off[g_below(8)];
}
static const void *g_pixels_ptr(int nullable)
{
    if (nullable && g_below(5) == 0) return NULL;
    static const unsigned off[] = {0, 1, 3, 4, 256u << 10, (256u << 10) + 1};
    return IN + off[g_below(6)];
}
static void *out_ptr(void) { return OUT; }
static void *out_ptr_keep(void) { return OUTK; }

/* glCallLists names: small names in the byte layout of `type`. */
static unsigned char lists_buf[64 * 4];
static int lists_bytes(GLenum type)
{
    switch (type) {
    case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_2_BYTES: return 2;
    case GL_3_BYTES: return 3;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: case GL_4_BYTES: return 4;
    default: return 1;
    }
}
static const void *g_lists(long long n, GLenum type)
{
    int cnt = clamp_n(n), w = lists_bytes(type);
    memset(lists_buf, 0, sizeof lists_buf);
    for (int k = 0; k < cnt; k++) {
        uint32_t name = g_below(10) == 0 ? g_below(256) : 1 + g_below(8);
        unsigned char *e = lists_buf + k * w;
        if (type == GL_FLOAT) { float fv = (float)name; memcpy(e, &fv, 4); }
        else if (type == GL_2_BYTES || type == GL_3_BYTES || type == GL_4_BYTES) e[w - 1] = (unsigned char)name;
        else if (w == 1) e[0] = (unsigned char)name;
        else if (w == 2) { GLushort v = (GLushort)name; memcpy(e, &v, 2); }
        else { GLuint v = name; memcpy(e, &v, 4); }
    }
    return lists_buf;
}
static void pr_lists(long long n, GLenum type)
{
    int cnt = clamp_n(n) * lists_bytes(type);
    fputs("(const GLubyte[]){", fz_out);
    for (int k = 0; k < cnt; k++) fprintf(fz_out, k ? ", %u" : "%u", lists_buf[k]);
    fputs("}", fz_out);
}

static const void *index_ptrs[64];
static const void *const *g_index_ptrs(long long n)
{
    int cnt = clamp_n(n);
    for (int k = 0; k < cnt; k++) index_ptrs[k] = g_zero_ptr();
    return index_ptrs;
}
static void pr_index_ptrs(long long n)
{
    int cnt = clamp_n(n);
    fputs("(const void *const[]){", fz_out);
    for (int k = 0; k < cnt; k++) { if (k) fputs(", ", fz_out); pr_ptr_in_area(index_ptrs[k]); }
    fputs("}", fz_out);
}

/* A list may hold at most one glCallList/glCallLists entry (and glCallLists only with n <= 1), so
 * a self-referencing list expands to a chain of at most MAX_LIST_NESTING calls, never a tree.
 * Otherwise the stream ends the list first (Mesa's glEndList always ends a list being compiled). */
static void fuzz_call(int f, int exec);
static int fz_exec_cur;
static int fz_func_endlist;
static void list_guard(long long n)
{
    if (st_compiling && (st_list_entries > 0 || n > 1)) {
        long saved = fz_index;
        fz_index = -fz_index - 1; /* printed as a negative index: the guard's glEndList */
        fuzz_call(fz_func_endlist, fz_exec_cur);
        fz_index = saved;
    }
}

#include "calls.c"

static char *keep;

static void emit(int f)
{
    fz_exec_cur = keep ? keep[fz_index] : 1;
    fuzz_call(f, fz_exec_cur);
    fz_index++;
}

static int func_index(const char *name)
{
    for (int i = 0; i < NFUNCS; i++)
        if (!strcmp(func_names[i], name)) return i;
    fprintf(stderr, "no %s in the table\n", name);
    exit(3);
}

int main(int argc, char **argv)
{
    if (argc < 3) { fprintf(stderr, "usage: %s SEED NCALLS [KEEP]\n", argv[0]); return 2; }
    uint64_t seed = strtoull(argv[1], NULL, 0);
    long ncalls = strtol(argv[2], NULL, 0);
    if (ncalls < 0 || ncalls > 100000) return 2;
    fz_out = stdout;
    if (argc > 3) {
        keep = calloc((size_t)ncalls + 1, 1);
        FILE *k = fopen(argv[3], "r");
        long i;
        if (!k) { perror(argv[3]); return 2; }
        while (fscanf(k, "%ld", &i) == 1)
            if (i >= 0 && i < ncalls) keep[i] = 1;
        fclose(k);
    }
    fz_setup();
    fz_rng = seed * 0x2545F4914F6CDD1Dull + 1;
    int f_begin = func_index("glBegin"), f_end = func_index("glEnd"), f_newlist = func_index("glNewList");
    fz_func_endlist = func_index("glEndList");
    int f_push[] = {func_index("glPushAttrib"), func_index("glPopAttrib"), func_index("glPushMatrix"),
                    func_index("glPopMatrix"), func_index("glPushClientAttrib"), func_index("glPopClientAttrib"),
                    func_index("glCallList"), func_index("glCallLists"), func_index("glMatrixMode")};
    int nvert = 0, vert[NFUNCS];
    for (int i = 0; i < NFUNCS; i++)
        if (func_vertexish[i]) vert[nvert++] = i;
    while (fz_index < ncalls) {
        uint32_t r = g_below(100);
        int f;
        if (st_in_begin) {
            if (r < 12) f = f_end;
            else if (r < 65) f = vert[g_below(nvert)];
            else f = (int)g_below(NFUNCS);
        } else {
            if (r < 8) f = f_begin;
            else if (r < 11) f = f_newlist;
            else if (r < 14 && st_compiling) f = fz_func_endlist;
            else if (r < 22) f = f_push[g_below(9)];
            else f = (int)g_below(NFUNCS);
        }
        emit(f);
    }
    /* Epilogue, always run: close any primitive and list, then read state. */
    fz_index = 1000000;
    keep = NULL;
    glEnd(); fprintf(fz_out, "X\tglEnd()\t-\t0x%x\t-\n", glGetError());
    glEndList(); fprintf(fz_out, "X\tglEndList()\t-\t0x%x\t-\n", glGetError());
    glFinish(); fprintf(fz_out, "X\tglFinish()\t-\t0x%x\t-\n", glGetError());
    uint32_t gsum = 2166136261u;
    for (int i = 0; i < NSTATE; i++) {
        out_prefill();
        glGetIntegerv(state_pnames[i].e, (GLint *)OUT);
        GLenum e = glGetError();
        uint32_t hi = fnv(OUT, 256, 2166136261u);
        out_prefill();
        glGetFloatv(state_pnames[i].e, (GLfloat *)OUT);
        GLenum e2 = glGetError();
        uint32_t hf = fnv(OUT, 256, 2166136261u);
        fprintf(fz_out, "G\t%s\t%08x/%08x\t0x%x/0x%x\n", state_pnames[i].name, hi, hf, e, e2);
        gsum = fnv(&hi, 4, fnv(&hf, 4, fnv(&e, 4, fnv(&e2, 4, gsum))));
    }
    fprintf(fz_out, "GETSUM\t%08x\n", gsum);
    fprintf(fz_out, "IMG\t%08x\n", fnv(fb_color, sizeof fb_color, 2166136261u));
    GLint dw = 0, dh = 0, dbytes = 0;
    void *dbuf = NULL;
    if (OSMesaGetDepthBuffer(fz_ctx, &dw, &dh, &dbytes, &dbuf) && dbuf && dw == FB_W && dh == FB_H)
        fprintf(fz_out, "DEPTH\t%08x\n", fnv(dbuf, (size_t)dw * dh * dbytes, 2166136261u));
    else
        fprintf(fz_out, "DEPTH\tnone\n");
    fprintf(fz_out, "END\n");
    fflush(fz_out);
    return 0;
}
