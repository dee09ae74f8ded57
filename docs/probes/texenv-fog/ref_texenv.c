/* ref_texenv.c - reference model of Mesa 22.3.6 llvmpipe's fixed-function fragment stage:
 * texture environment (legacy modes and GL_COMBINE), colour sum, fog blend, RGBA8 output.
 * Plain C, no GL calls.  Included by val_texenv.c (build: see there).
 * compile flags that matter: -ffp-contract=off (every op below is one IEEE f32 op, no fusion),
 * except the exp2 polynomial which uses fmaf() exactly where gallivm uses llvm.fmuladd.
 *
 * How the model mirrors Mesa:
 *  - calculate_derived_texenv() (texstate.c:172) maps legacy modes to combiner state;
 *  - emit_texenv()/emit_combine() (ff_fragment_shader.cpp:513-712) give the op order;
 *  - the GLSL->NIR pipeline is scalar and optimised with nir_opt_algebraic; the only rewrites
 *    that change bits for these shapes are
 *      ~fadd(fmul(a,b), fmul(a,c)) -> fmul(a, fadd(b,c))          (nir_opt_algebraic.py:153)
 *      ~fadd(a, fadd(fneg(a), b))  -> b ;  ~fadd(fneg a, a) -> 0    (:173/:174/:169)
 *    applied on the SSA graph (CSE'd), so the model builds a hash-consed expression DAG per
 *    state and evaluates it per pixel.
 */
#include <math.h>
#include <string.h>
#include <stdint.h>
#include <stdlib.h>

#ifndef GL_ALPHA
#include <GL/gl.h>
#endif
#ifndef GL_COMBINE
#define GL_COMBINE 0x8570
#define GL_COMBINE_RGB 0x8571
#define GL_COMBINE_ALPHA 0x8572
#define GL_RGB_SCALE 0x8573
#define GL_ADD_SIGNED 0x8574
#define GL_INTERPOLATE 0x8575
#define GL_CONSTANT 0x8576
#define GL_PRIMARY_COLOR 0x8577
#define GL_PREVIOUS 0x8578
#define GL_SUBTRACT 0x84E7
#define GL_DOT3_RGB 0x86AE
#define GL_DOT3_RGBA 0x86AF
#define GL_TEXTURE0 0x84C0
#endif

typedef struct {
    int enabled;               /* enabled AND complete (incomplete = disabled, texstate.c:838) */
    unsigned base_format;      /* GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA */
    unsigned env_mode;         /* GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD, GL_COMBINE */
    unsigned combine_rgb, combine_alpha;
    unsigned src_rgb[3], src_alpha[3], op_rgb[3], op_alpha[3];
    int rgb_scale, alpha_scale;   /* 1, 2, 4 */
    float env_color[4];           /* as passed to glTexEnvfv (the model clamps) */
} te_unit;

typedef struct {
    int nunits;                 /* units 0..nunits-1 considered */
    te_unit unit[8];
    int color_sum;              /* secondary colour added: GL_COLOR_SUM or (lighting && SEPARATE_SPECULAR) */
    int primary_uniform;        /* colour not a varying (no per-vertex colour): PREVIOUS at unit 0 is a
                                   different SSA value from PRIMARY_COLOR (matters for the rewrites only) */
    unsigned fog_mode;          /* 0 (fog off), GL_LINEAR, GL_EXP, GL_EXP2 */
    float fog_start, fog_end, fog_density, fog_color[4];
    int float_buffer;           /* colour buffer not fixed-point: with the default GL_CLAMP_FRAGMENT_COLOR = FIXED_ONLY
                                   the env and fog colours are NOT clamped (prog_statevars.c:298/306) */
} te_state;

/* ------------------------------------------------------------------ mini NIR
 * Scalar SSA instructions in program order; hash-consing = nir_opt_cse (commutative ops match in either
 * order, the first instruction's operand order is kept).  te_optimize() then runs the loop
 * { DCE; CSE; nir_opt_algebraic (worklist: last instruction first, nir_search.c:940); constant folding }
 * to a fixpoint, with the subset of nir_opt_algebraic.py rules that can fire on these shaders. */
enum { N_CONST, N_TEX, N_ENV, N_PRIM, N_SEC, N_FOGC, N_FOGP, N_FOGCOL, N_ADD, N_MUL, N_NEG, N_MAX, N_MIN, N_EXP2, N_SUB };
#define TE_MAXN 4096
typedef struct { int op, a, b; float k; int removed; } te_node;
typedef struct { te_node n[TE_MAXN]; int nn; int order[TE_MAXN]; int no; int out[4]; } te_dag;

static int is_alu(int op) { return op >= N_ADD; }
static int is_comm(int op) { return op == N_ADD || op == N_MUL || op == N_MAX || op == N_MIN; }
static int nsrc(int op) { return op == N_NEG || op == N_EXP2 ? 1 : (is_alu(op) ? 2 : 0); }

/* find an equal leaf/constant or append a new one before program position `pos` (-1: at end) */
static int dag_emit(te_dag *d, int op, int a, int b, float k, int pos) {
    /* ALU instructions are never merged on creation: glsl_to_nir and nir_builder don't; the DCE-then-CSE of
     * te_optimize() does it (dead code goes first, so a dead earlier twin cannot impose its operand order) */
    for (int i = 0; i < d->nn && !is_alu(op); i++) {
        te_node *x = &d->n[i];
        if (x->removed || x->op != op) continue;
        if (op == N_CONST) { if (x->k == k) return i; continue; }
        if (!is_alu(op)) { if (x->a == a) return i; continue; }
        if ((x->a == a && x->b == b) || (is_comm(op) && x->a == b && x->b == a)) return i;
    }
    int i = d->nn++;
    te_node *x = &d->n[i];
    x->op = op; x->a = a; x->b = nsrc(op) == 2 ? b : 0; x->k = k; x->removed = 0;
    if (pos < 0) d->order[d->no++] = i;
    else {
        int p = 0; while (d->order[p] != pos) p++;
        memmove(&d->order[p + 1], &d->order[p], (size_t)(d->no - p) * sizeof(int));
        d->order[p] = i; d->no++;
    }
    return i;
}
static int leaf(te_dag *d, int op, int idx) { return dag_emit(d, op, idx, 0, 0, -1); }
static int kst(te_dag *d, float k) { return dag_emit(d, N_CONST, 0, 0, k, -1); }
static int is_k(const te_dag *d, int i, float k) { return d->n[i].op == N_CONST && d->n[i].k == k; }
static int e_neg(te_dag *d, int a) { return dag_emit(d, N_NEG, a, 0, 0, -1); }
static int e_mul(te_dag *d, int a, int b) { return dag_emit(d, N_MUL, a, b, 0, -1); }
static int e_add(te_dag *d, int a, int b) { return dag_emit(d, N_ADD, a, b, 0, -1); }
/* GLSL ir_binop_sub becomes the NIR opcode fsub (glsl_to_nir.cpp:2177), lowered to fadd(a, fneg b) by
 * nir_opt_algebraic.py:1637 only when the pass reaches it: until then other rules cannot see through it */
static int e_sub(te_dag *d, int a, int b) { return dag_emit(d, N_SUB, a, b, 0, -1); }
static int e_sat(te_dag *d, int a) {   /* fsat lowered (lower_fsat): fmin(fmax(a, 0), 1) */
    int z = kst(d, 0.0f), o = kst(d, 1.0f);
    return dag_emit(d, N_MIN, dag_emit(d, N_MAX, a, z, 0, -1), o, 0, -1);
}

static int uses(const te_dag *d, int v) {
    int u = 0;
    for (int i = 0; i < d->nn; i++) {
        const te_node *x = &d->n[i];
        if (x->removed || !is_alu(x->op)) continue;
        if (x->a == v) u++;
        if (nsrc(x->op) == 2 && x->b == v) u++;
    }
    for (int c = 0; c < 4; c++) if (d->out[c] == v) u++;
    return u;
}
static void rewrite_uses(te_dag *d, int from, int to) {
    for (int i = 0; i < d->nn; i++) {
        te_node *x = &d->n[i];
        if (x->removed || !is_alu(x->op)) continue;
        if (x->a == from) x->a = to;
        if (nsrc(x->op) == 2 && x->b == from) x->b = to;
    }
    for (int c = 0; c < 4; c++) if (d->out[c] == from) d->out[c] = to;
}
static int isop(const te_dag *d, int v, int op) { return d->n[v].op == op; }
static int isconst(const te_dag *d, int v) { return d->n[v].op == N_CONST; }

/* try the rules on instruction i; returns the replacement value or -1 */
static int try_rules(te_dag *d, int i) {
    te_node x = d->n[i];
    int s[2] = {x.a, x.b};
    if (x.op == N_NEG) {
        if (isop(d, x.a, N_NEG)) return d->n[x.a].a;                                   /* fneg(fneg a) */
        if (isconst(d, x.a)) return dag_emit(d, N_CONST, 0, 0, -d->n[x.a].k, i);
        return -1;
    }
    if (x.op == N_MUL) {
        for (int f = 0; f < 2; f++) {
            int a = s[f], b = s[1 - f];
            if (is_k(d, b, 1.0f)) return a;                                               /* fmul(a, 1) */
            if (is_k(d, b, 0.0f)) return b;                                               /* ~fmul(a, 0) */
            if (is_k(d, b, -1.0f)) return dag_emit(d, N_NEG, a, 0, 0, i);
        }
        if (isconst(d, s[0]) && isconst(d, s[1])) return dag_emit(d, N_CONST, 0, 0, d->n[s[0]].k * d->n[s[1]].k, i);
        return -1;
    }
    if (x.op == N_SUB) {
        if (isconst(d, s[0]) && isconst(d, s[1])) return dag_emit(d, N_CONST, 0, 0, d->n[s[0]].k - d->n[s[1]].k, i);
        return dag_emit(d, N_ADD, s[0], dag_emit(d, N_NEG, s[1], 0, 0, i), 0, i);
    }
    if (x.op == N_MAX || x.op == N_MIN) {
        if (isconst(d, s[0]) && isconst(d, s[1]))
            return dag_emit(d, N_CONST, 0, 0, x.op == N_MAX ? fmaxf(d->n[s[0]].k, d->n[s[1]].k) : fminf(d->n[s[0]].k, d->n[s[1]].k), i);
        return -1;
    }
    if (x.op != N_ADD) return -1;
    if (isconst(d, s[0]) && isconst(d, s[1])) return dag_emit(d, N_CONST, 0, 0, d->n[s[0]].k + d->n[s[1]].k, i);
    for (int f = 0; f < 2; f++) if (is_k(d, s[1 - f], 0.0f)) return s[f];              /* ~fadd(a, 0) */
    /* :153  ~fadd(fmul(a,b), fmul(a,c)) -> fmul(a, fadd(b,c)) */
    for (int comb = 0; comb < 8; comb++) {
        int p = s[comb & 1], q = s[1 - (comb & 1)];
        if (!isop(d, p, N_MUL) || !isop(d, q, N_MUL)) break;
        int pa = (comb & 2) ? d->n[p].b : d->n[p].a, pb = (comb & 2) ? d->n[p].a : d->n[p].b;
        int qa = (comb & 4) ? d->n[q].b : d->n[q].a, qc = (comb & 4) ? d->n[q].a : d->n[q].b;
        if (pa == qa) return dag_emit(d, N_MUL, pa, dag_emit(d, N_ADD, pb, qc, 0, i), 0, i);
    }
    /* :169  ~fadd(fneg(a), a) -> 0 */
    for (int f = 0; f < 2; f++) if (isop(d, s[f], N_NEG) && d->n[s[f]].a == s[1 - f]) return dag_emit(d, N_CONST, 0, 0, 0.0f, i);
    /* :173  ~fadd(fneg(a), fadd(a, b)) -> b ;  :174  ~fadd(a, fadd(fneg(a), b)) -> b */
    for (int f = 0; f < 2; f++) {
        int a = s[f], y = s[1 - f];
        if (!isop(d, y, N_ADD)) continue;
        for (int g = 0; g < 2; g++) {
            int u = g ? d->n[y].b : d->n[y].a, v = g ? d->n[y].a : d->n[y].b;
            if (isop(d, a, N_NEG) && d->n[a].a == u) return v;
            if (isop(d, u, N_NEG) && d->n[u].a == a) return v;
        }
    }
    /* :1659/:1660  ~fadd(is_used_once)(fadd(is_used_once)(a !const, b fmul | b !const), #c) -> fadd(fadd(a, c), b) */
    for (int rule = 0; rule < 2; rule++) {
        if (uses(d, i) != 1) break;
        for (int comb = 0; comb < 4; comb++) {
            int in = s[comb & 1], c = s[1 - (comb & 1)];
            if (!isop(d, in, N_ADD) || !isconst(d, c) || uses(d, in) != 1) continue;
            int a = (comb & 2) ? d->n[in].b : d->n[in].a, b = (comb & 2) ? d->n[in].a : d->n[in].b;
            if (isconst(d, a)) continue;
            if (rule == 0 ? !isop(d, b, N_MUL) : isconst(d, b)) continue;
            return dag_emit(d, N_ADD, dag_emit(d, N_ADD, a, c, 0, i), b, 0, i);
        }
    }
    /* :1675  ~fadd(#a, fadd(b !const, #c)) -> fadd(fadd(a, c), b)
     * :1676  ~fadd(#a, fneg(fadd(b !const, #c))) -> fadd(fadd(a, fneg c), fneg b) */
    for (int comb = 0; comb < 4; comb++) {
        int a = s[comb & 1], y = s[1 - (comb & 1)];
        if (!isconst(d, a)) continue;
        int neg = 0;
        if (isop(d, y, N_NEG)) { neg = 1; y = d->n[y].a; }
        if (!isop(d, y, N_ADD)) continue;
        int b = (comb & 2) ? d->n[y].b : d->n[y].a, c = (comb & 2) ? d->n[y].a : d->n[y].b;
        if (isconst(d, b) || !isconst(d, c)) continue;
        if (!neg) return dag_emit(d, N_ADD, dag_emit(d, N_ADD, a, c, 0, i), b, 0, i);
        return dag_emit(d, N_ADD, dag_emit(d, N_ADD, a, dag_emit(d, N_NEG, c, 0, 0, i), 0, i), dag_emit(d, N_NEG, b, 0, 0, i), 0, i);
    }
    /* :1687  ~fadd(fadd(is_used_once)(a fmul, b fmul), c !fmul) -> fadd(fadd(a, c), b) */
    for (int comb = 0; comb < 4; comb++) {
        int in = s[comb & 1], c = s[1 - (comb & 1)];
        if (!isop(d, in, N_ADD) || isop(d, c, N_MUL) || uses(d, in) != 1) continue;
        int a = (comb & 2) ? d->n[in].b : d->n[in].a, b = (comb & 2) ? d->n[in].a : d->n[in].b;
        if (!isop(d, a, N_MUL) || !isop(d, b, N_MUL)) continue;
        return dag_emit(d, N_ADD, dag_emit(d, N_ADD, a, c, 0, i), b, 0, i);
    }
    return -1;
}

static int dce(te_dag *d) {
    int prog = 0, again = 1;
    while (again) {
        again = 0;
        for (int i = 0; i < d->nn; i++)
            if (!d->n[i].removed && is_alu(d->n[i].op) && uses(d, i) == 0) { d->n[i].removed = 1; again = prog = 1; }
    }
    return prog;
}
static int cse(te_dag *d) {
    int prog = 0;
    for (int p = 0; p < d->no; p++) {
        int i = d->order[p];
        te_node *x = &d->n[i];
        if (x->removed || !is_alu(x->op)) continue;
        for (int q = p + 1; q < d->no; q++) {
            int j = d->order[q];
            te_node *y = &d->n[j];
            if (y->removed || y->op != x->op) continue;
            if ((y->a == x->a && y->b == x->b) || (is_comm(x->op) && y->a == x->b && y->b == x->a)) {
                rewrite_uses(d, j, i); y->removed = 1; prog = 1;
            }
        }
    }
    return prog;
}
static int algebraic(te_dag *d) {
    static int off = -1; if (off < 0) off = getenv("TE_NORULES") != NULL;   /* ablation: plain evaluation order */
    if (off) return 0;
    static int wl[8 * TE_MAXN]; int head = 0, tail = 0, prog = 0;
    static unsigned char done[TE_MAXN];
    memset(done, 0, sizeof done);
    for (int p = d->no - 1; p >= 0; p--) { int i = d->order[p]; if (!d->n[i].removed && is_alu(d->n[i].op)) wl[tail++] = i; }
    while (head < tail) {
        int i = wl[head++];
        if (d->n[i].removed || done[i]) continue;
        int r = try_rules(d, i);
        if (r < 0 || r == i) continue;
        prog = 1;
        rewrite_uses(d, i, r);
        d->n[i].removed = 1; done[i] = 1;
        for (int j = 0; j < d->nn && tail < 8 * TE_MAXN; j++)      /* users of the replacement */
            if (!d->n[j].removed && is_alu(d->n[j].op) && (d->n[j].a == r || (nsrc(d->n[j].op) == 2 && d->n[j].b == r)))
                wl[tail++] = j;
    }
    return prog;
}
static void te_optimize(te_dag *d) {
    for (int it = 0; it < 50; it++) {
        int p = 0;
        p |= dce(d);
        p |= cse(d);
        p |= algebraic(d);
        if (!p) break;
    }
    dce(d);
}

/* ------------------------------------------------------------------ program construction */
typedef struct { te_dag d; } te_prog;


static void derive_legacy(const te_unit *in, te_unit *u) {   /* texstate.c calculate_derived_texenv */
    unsigned f = in->base_format, mode = in->env_mode, mrgb, ma;
    *u = *in;
    if (mode == GL_COMBINE) return;
    unsigned s_rgb[3] = {GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT}, s_a[3] = {GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
    unsigned o_rgb[3] = {GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA}, o_a[3] = {GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA};
    if (f == GL_ALPHA) s_rgb[0] = GL_PREVIOUS;
    if (f == GL_LUMINANCE || f == GL_RGB) s_a[0] = GL_PREVIOUS;
    switch (mode) {
    case GL_REPLACE: case GL_MODULATE:
        mrgb = f == GL_ALPHA ? GL_REPLACE : mode; ma = mode; break;
    case GL_DECAL:
        mrgb = GL_INTERPOLATE; ma = GL_REPLACE; s_a[0] = GL_PREVIOUS;
        if (f == GL_ALPHA || f == GL_LUMINANCE || f == GL_LUMINANCE_ALPHA || f == GL_INTENSITY) s_rgb[0] = GL_PREVIOUS;
        else if (f == GL_RGB) mrgb = GL_REPLACE;
        else s_rgb[2] = GL_TEXTURE;
        break;
    case GL_BLEND:
        mrgb = GL_INTERPOLATE; ma = GL_MODULATE;
        if (f == GL_ALPHA) mrgb = GL_REPLACE;
        else {
            if (f == GL_INTENSITY) { ma = GL_INTERPOLATE; s_a[0] = GL_CONSTANT; o_a[2] = GL_SRC_ALPHA; }
            s_rgb[2] = GL_TEXTURE; s_a[2] = GL_TEXTURE; s_rgb[0] = GL_CONSTANT; o_rgb[2] = GL_SRC_COLOR;
        }
        break;
    default: /* GL_ADD */
        mrgb = f == GL_ALPHA ? GL_REPLACE : GL_ADD; ma = f == GL_INTENSITY ? GL_ADD : GL_MODULATE; break;
    }
    u->combine_rgb = s_rgb[0] != GL_PREVIOUS ? mrgb : GL_REPLACE;
    u->combine_alpha = s_a[0] != GL_PREVIOUS ? ma : GL_REPLACE;
    memcpy(u->src_rgb, s_rgb, sizeof s_rgb); memcpy(u->src_alpha, s_a, sizeof s_a);
    memcpy(u->op_rgb, o_rgb, sizeof o_rgb); memcpy(u->op_alpha, o_a, sizeof o_a);
    u->rgb_scale = u->alpha_scale = 1;
}

static int nargs(unsigned m) {
    return m == GL_REPLACE ? 1 : (m == GL_INTERPOLATE ? 3 : 2);
}
static int need_sat(unsigned m) { return !(m == GL_REPLACE || m == GL_MODULATE || m == GL_INTERPOLATE); }

/* channel c (0..3) of a combiner source, with operand applied */
static int src_chan(te_prog *p, const te_state *s, int unit, unsigned src, unsigned opnd, int c, const int prev[4]) {
    te_dag *d = &p->d;
    int comp = (opnd == GL_SRC_ALPHA || opnd == GL_ONE_MINUS_SRC_ALPHA) ? 3 : c;
    int v;
    if (src == GL_TEXTURE || (src >= GL_TEXTURE0 && src < GL_TEXTURE0 + 8)) {
        int tu = src == GL_TEXTURE ? unit : (int)(src - GL_TEXTURE0);
        v = (tu < s->nunits && s->unit[tu].enabled) ? leaf(d, N_TEX, tu * 4 + comp) : kst(d, 0.0f); /* dummy_tex = 0 */
    } else if (src == GL_CONSTANT) v = leaf(d, N_ENV, unit * 4 + comp);
    else if (src == GL_PRIMARY_COLOR) v = leaf(d, N_PRIM, comp);
    else v = prev[comp];   /* GL_PREVIOUS */
    if (opnd == GL_ONE_MINUS_SRC_COLOR || opnd == GL_ONE_MINUS_SRC_ALPHA) v = e_sub(d, kst(d, 1.0f), v);
    return v;
}

static int combine_chan(te_prog *p, const te_state *s, int unit, unsigned mode, const unsigned *src, const unsigned *op,
                        int c, const int prev[4]) {
    te_dag *d = &p->d;
    int a[3] = {0, 0, 0};
    int n = nargs(mode);
    if (mode == GL_DOT3_RGB || mode == GL_DOT3_RGBA) {
        /* tmp = src*2 + -1 per component, dot3 lowered as ((z*z') + (y*y')) + (x*x') (see nir_3.txt) */
        int t0[3], t1[3];
        for (int k = 0; k < 3; k++) {
            int s0 = src_chan(p, s, unit, src[0], op[0], k, prev), s1 = src_chan(p, s, unit, src[1], op[1], k, prev);
            t0[k] = e_add(d, e_mul(d, s0, kst(d, 2.0f)), kst(d, -1.0f));
            t1[k] = e_add(d, e_mul(d, s1, kst(d, 2.0f)), kst(d, -1.0f));
        }
        int m2 = e_mul(d, t0[2], t1[2]), m1 = e_mul(d, t0[1], t1[1]), m0 = e_mul(d, t0[0], t1[0]);
        return e_add(d, e_add(d, m2, m1), m0);
    }
    for (int i = 0; i < n; i++) a[i] = src_chan(p, s, unit, src[i], op[i], c, prev);
    switch (mode) {
    case GL_REPLACE: return a[0];
    case GL_MODULATE: return e_mul(d, a[0], a[1]);
    case GL_ADD: return e_add(d, a[0], a[1]);
    case GL_ADD_SIGNED: return e_add(d, e_add(d, a[0], a[1]), kst(d, -0.5f));
    case GL_SUBTRACT: return e_sub(d, a[0], a[1]);
    default: /* GL_INTERPOLATE: a0*a2 + a1*(1-a2) */
        return e_add(d, e_mul(d, a[0], a[2]), e_mul(d, a[1], e_sub(d, kst(d, 1.0f), a[2])));
    }
}

static int scale_shift(int s) { return s == 4 ? 2 : (s == 2 ? 1 : 0); }

static void te_build(te_prog *p, const te_state *s) {
    te_dag *d = &p->d;
    d->nn = 0; d->no = 0; memset(d->out, -1, sizeof d->out);
    int prev[4];
    for (int c = 0; c < 4; c++) prev[c] = s->primary_uniform ? leaf(d, N_PRIM, 4 + c) : leaf(d, N_PRIM, c);
    for (int un = 0; un < s->nunits; un++) {
        if (!s->unit[un].enabled) continue;          /* disabled/incomplete unit: PREVIOUS passes */
        te_unit u; derive_legacy(&s->unit[un], &u);
        int rgb_shift = scale_shift(u.rgb_scale), a_shift = scale_shift(u.alpha_scale);
        if (u.combine_rgb == GL_DOT3_RGBA && u.env_mode != GL_COMBINE) { rgb_shift = a_shift = 0; }
        int rsat = rgb_shift ? 0 : need_sat(u.combine_rgb);
        int asat = a_shift ? 0 : need_sat(u.combine_alpha);
        int r[4];
        if (u.combine_rgb == GL_DOT3_RGBA) {
            int v = combine_chan(p, s, un, u.combine_rgb, u.src_rgb, u.op_rgb, 0, prev);
            if (rsat) v = e_sat(d, v);
            r[0] = r[1] = r[2] = r[3] = v;
        } else {
            for (int c = 0; c < 3; c++) {
                r[c] = combine_chan(p, s, un, u.combine_rgb, u.src_rgb, u.op_rgb, c, prev);
                if (rsat) r[c] = e_sat(d, r[c]);
            }
            r[3] = combine_chan(p, s, un, u.combine_alpha, u.src_alpha, u.op_alpha, 3, prev);
            if (asat) r[3] = e_sat(d, r[3]);
        }
        if (rgb_shift || a_shift) {
            for (int c = 0; c < 4; c++)
                r[c] = e_sat(d, e_mul(d, r[c], kst(d, (float)(1 << (c == 3 ? a_shift : rgb_shift)))));
        }
        memcpy(prev, r, sizeof r);
    }
    if (s->color_sum)
        for (int c = 0; c < 3; c++) prev[c] = e_add(d, prev[c], leaf(d, N_SEC, c));
    if (s->fog_mode) {
        int fc = leaf(d, N_FOGC, 0), f;
        if (s->fog_mode == GL_LINEAR) f = e_add(d, e_mul(d, fc, leaf(d, N_FOGP, 0)), leaf(d, N_FOGP, 1));
        else if (s->fog_mode == GL_EXP) f = dag_emit(d, N_EXP2, e_neg(d, e_mul(d, fc, leaf(d, N_FOGP, 2))), 0, 0, -1);
        else { int t = e_mul(d, fc, leaf(d, N_FOGP, 3)); f = dag_emit(d, N_EXP2, e_neg(d, e_mul(d, t, t)), 0, 0, -1); }
        f = e_sat(d, f);
        int omf = e_sub(d, kst(d, 1.0f), f);
        for (int c = 0; c < 3; c++)
            prev[c] = e_add(d, e_mul(d, leaf(d, N_FOGCOL, c), omf), e_mul(d, prev[c], f));
    }
    memcpy(p->d.out, prev, sizeof prev);
    te_optimize(d);
}

/* ------------------------------------------------------------------ arithmetic */
/* gallivm lp_build_exp2 (lp_bld_arit.c:3231): clamp to [-126.99999, 128], floor/fract,
 * degree-5 minimax polynomial evaluated with fused multiply-adds (lp_build_polynomial, :3144). */
static float lp_exp2(float x) {
    static const float c[6] = {1.0f, 0.693153073200168932794f, 0.240153617044375388211f,
                               0.0558263180532956664775f, 0.00898934009049466391101f, 0.00187757667519147912699f};
    if (x > 128.0f) x = 128.0f;
    if (x < -126.99999f) x = -126.99999f;
    float ip = floorf(x);
    float fp = x - ip;
    int32_t e = ((int32_t)ip + 127) << 23;
    float expip; memcpy(&expip, &e, 4);
    float x2 = fp * fp;
    float odd = c[5], even = c[4];
    odd = fmaf(x2, odd, c[3]);
    even = fmaf(x2, even, c[2]);
    odd = fmaf(x2, odd, c[1]);
    even = fmaf(x2, even, c[0]);
    float poly = fmaf(odd, fp, even);
    return expip * poly;
}

static float clamp01(float v) { return v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v); }

/* fog uniforms: prog_statevars.c:588 STATE_FOG_PARAMS_OPTIMIZED */
static void te_fog_params(const te_state *s, float p[4]) {
    float val = (s->fog_end == s->fog_start) ? 1.0f : (float)(-1.0f / (s->fog_end - s->fog_start));
    p[0] = val;
    p[1] = s->fog_end * -val;
    p[2] = (float)((double)s->fog_density * 1.4426950408889634074);   /* M_LOG2E */
    p[3] = (float)((double)s->fog_density * 1.201122408786449815);    /* ONE_DIV_SQRT_LN2 */
}

/* texture result for a texel (bytes as uploaded from GL_RGBA data): c * (1/255f) (p_texel),
 * components per base format (GL 2.1 table 3.21; L=R, I=R, LA=(R,A) when uploaded from RGBA) */
static void te_texel(unsigned fmt, const unsigned char t[4], float o[4]) {
    const float k = 1.0f / 255.0f;
    float r = t[0] * k, g = t[1] * k, b = t[2] * k, a = t[3] * k;
    switch (fmt) {
    case GL_ALPHA: o[0] = o[1] = o[2] = 0.0f; o[3] = a; break;
    case GL_LUMINANCE: o[0] = o[1] = o[2] = r; o[3] = 1.0f; break;
    case GL_LUMINANCE_ALPHA: o[0] = o[1] = o[2] = r; o[3] = a; break;
    case GL_INTENSITY: o[0] = o[1] = o[2] = o[3] = r; break;
    case GL_RGB: o[0] = r; o[1] = g; o[2] = b; o[3] = 1.0f; break;
    default: o[0] = r; o[1] = g; o[2] = b; o[3] = a; break;
    }
}

typedef struct { float tex[32], env[32], prim[8], sec[3], fogc, fogp[4], fogcol[3]; } te_inputs;

static float te_eval_node(const te_dag *d, int i, float *val, unsigned char *done, const te_inputs *in) {
    if (done[i]) return val[i];
    const te_node *x = &d->n[i];
    float v = 0;
    switch (x->op) {
    case N_CONST: v = x->k; break;
    case N_TEX: v = in->tex[x->a]; break;
    case N_ENV: v = in->env[x->a]; break;
    case N_PRIM: v = in->prim[x->a]; break;
    case N_SEC: v = in->sec[x->a]; break;
    case N_FOGC: v = in->fogc; break;
    case N_FOGP: v = in->fogp[x->a]; break;
    case N_FOGCOL: v = in->fogcol[x->a]; break;
    case N_ADD: v = te_eval_node(d, x->a, val, done, in) + te_eval_node(d, x->b, val, done, in); break;
    case N_MUL: v = te_eval_node(d, x->a, val, done, in) * te_eval_node(d, x->b, val, done, in); break;
    case N_NEG: v = -te_eval_node(d, x->a, val, done, in); break;
    case N_SUB: v = te_eval_node(d, x->a, val, done, in) - te_eval_node(d, x->b, val, done, in); break;
    case N_MAX: v = fmaxf(te_eval_node(d, x->a, val, done, in), te_eval_node(d, x->b, val, done, in)); break;
    case N_MIN: v = fminf(te_eval_node(d, x->a, val, done, in), te_eval_node(d, x->b, val, done, in)); break;
    case N_EXP2: v = lp_exp2(te_eval_node(d, x->a, val, done, in)); break;
    }
    if (x->op >= N_ADD && fabsf(v) < 1.17549435e-38f) v = 0.0f * v;   /* shaders run with FTZ/DAZ (lp_rast.c:1113) */
    done[i] = 1; val[i] = v;
    return v;
}

/* Fragment colour (float, before the colour-buffer conversion).
 * texel[u]: bytes of unit u's texel; prim: primary colour as the fragment sees it (vertex-clamped);
 * sec: secondary colour; fogc: interpolated fog coordinate (already |.| from the vertex stage). */
static void te_eval(const te_prog *p, const te_state *s, const unsigned char texel[8][4], const float prim[4],
                    const float sec[3], float fogc, float out[4]) {
    te_inputs in;
    memset(&in, 0, sizeof in);
    for (int u = 0; u < s->nunits; u++) {
        te_texel(s->unit[u].base_format, texel[u], &in.tex[u * 4]);
        for (int c = 0; c < 4; c++) in.env[u * 4 + c] = s->float_buffer ? s->unit[u].env_color[c] : clamp01(s->unit[u].env_color[c]);  /* STATE_TEXENV_COLOR */
    }
    for (int c = 0; c < 4; c++) in.prim[c] = in.prim[4 + c] = prim[c];
    for (int c = 0; c < 3; c++) { in.sec[c] = sec[c]; in.fogcol[c] = s->float_buffer ? s->fog_color[c] : clamp01(s->fog_color[c]); }
    in.fogc = fogc;
    te_fog_params(s, in.fogp);
    static float val[TE_MAXN]; static unsigned char done[TE_MAXN];
    memset(done, 0, (size_t)p->d.nn);
    for (int c = 0; c < 4; c++) out[c] = te_eval_node(&p->d, p->d.out[c], val, done, &in);
}

/* colour-buffer conversion for RGBA8 (mesa-behaviour.md §3): lrintf(clamp01(c) * 255f), NaN -> 0 */
static unsigned char te_unorm8(float c) {
    if (!(c > 0.0f)) return 0;
    if (c > 1.0f) c = 1.0f;
    return (unsigned char)lrintf(c * 255.0f);
}

/* debugging aid: print the optimised expression of each output channel */
static void te_print_node(const te_dag *d, int i) {
    const te_node *x = &d->n[i];
    static const char *ln[] = {"", "tex", "env", "prim", "sec", "fogc", "fogp", "fogcol"};
    switch (x->op) {
    case N_CONST: printf("%.9g", x->k); return;
    case N_ADD: printf("("); te_print_node(d, x->a); printf(" + "); te_print_node(d, x->b); printf(")"); return;
    case N_MUL: printf("("); te_print_node(d, x->a); printf(" * "); te_print_node(d, x->b); printf(")"); return;
    case N_NEG: printf("-"); te_print_node(d, x->a); return;
    case N_SUB: printf("("); te_print_node(d, x->a); printf(" - "); te_print_node(d, x->b); printf(")"); return;
    case N_MAX: printf("max("); te_print_node(d, x->a); printf(", "); te_print_node(d, x->b); printf(")"); return;
    case N_MIN: printf("min("); te_print_node(d, x->a); printf(", "); te_print_node(d, x->b); printf(")"); return;
    case N_EXP2: printf("exp2("); te_print_node(d, x->a); printf(")"); return;
    default: printf("%s%d.%c", ln[x->op], x->a / 4, "xyzw"[x->a % 4]); return;
    }
}
static void te_print(const te_prog *p) {
    for (int c = 0; c < 4; c++) { printf("   out.%c = ", "xyzw"[c]); te_print_node(&p->d, p->d.out[c]); printf("\n"); }
}
