/* Driver for the reference models ref_texenv.c and ref_fog.c (copied verbatim from
 * /work/probes/texenv-fog, where they were verified bit-exact against Mesa 22.3.6 llvmpipe).
 * Used by crates/raster/tests/texenv_differential.rs, which builds it with
 *   cc -O1 -ffp-contract=off -o driver driver.c -lm
 * and talks to it over stdin/stdout in little-endian 32-bit words:
 *   request 1 (program): nunits, then per unit 22 words (enabled, base format, env mode,
 *     combine rgb, combine alpha, src rgb[3], src alpha[3], op rgb[3], op alpha[3], rgb scale,
 *     alpha scale, env colour[4] as float bits), color_sum, primary_uniform, fog mode, fog
 *     start, end, density, colour[4], no_rules, n; then n inputs of 40 words (primary[4],
 *     secondary[3], fog coordinate, texels[8][4], floats). Reply: n x 4 floats, the fragment
 *     colour before the colour-buffer conversion (te_eval with float texels).
 *   request 2 (vertex fog coordinate): n, then n x 23 words (source, eye_pos_computed,
 *     mv[16], obj[4], attr). Reply: n floats (fog_vertex).
 *   request 3 (exp2): n, then n floats. Reply: n x 2 floats (lp_exp2 of ref_texenv.c,
 *     fog_exp2 of ref_fog.c).
 *   request 4 (fog parameters): start, end, density. Reply: 4 floats (te_fog_params).
 *   request 0: exit.
 * The GL enums the models use are defined here so that no GL headers are needed. */
#include <stdio.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define GL_ALPHA 0x1906
#define GL_RGB 0x1907
#define GL_RGBA 0x1908
#define GL_LUMINANCE 0x1909
#define GL_LUMINANCE_ALPHA 0x190A
#define GL_INTENSITY 0x8049
#define GL_REPLACE 0x1E01
#define GL_MODULATE 0x2100
#define GL_DECAL 0x2101
#define GL_BLEND 0x0BE2
#define GL_ADD 0x0104
#define GL_TEXTURE 0x1702
#define GL_SRC_COLOR 0x0300
#define GL_ONE_MINUS_SRC_COLOR 0x0301
#define GL_SRC_ALPHA 0x0302
#define GL_ONE_MINUS_SRC_ALPHA 0x0303
#define GL_LINEAR 0x2601
#define GL_EXP 0x0800
#define GL_EXP2 0x0801

/* The model reads TE_NORULES once from the environment; the driver sets it per request. */
static int g_no_rules;
#define getenv(name) (g_no_rules ? "1" : NULL)
#include "ref_texenv.c"
#undef getenv
#include "ref_fog.c"

static uint32_t rd(void) {
    uint32_t w;
    if (fread(&w, 4, 1, stdin) != 1) exit(2);
    return w;
}
static float rdf(void) { uint32_t w = rd(); float f; memcpy(&f, &w, 4); return f; }
static void wrf(float f) { fwrite(&f, 4, 1, stdout); }

static te_prog prog;

static void program(void) {
    te_state s;
    memset(&s, 0, sizeof s);
    s.nunits = (int)rd();
    if (s.nunits > 8) exit(3);
    for (int u = 0; u < s.nunits; u++) {
        te_unit *t = &s.unit[u];
        t->enabled = (int)rd();
        t->base_format = rd();
        t->env_mode = rd();
        t->combine_rgb = rd();
        t->combine_alpha = rd();
        for (int i = 0; i < 3; i++) t->src_rgb[i] = rd();
        for (int i = 0; i < 3; i++) t->src_alpha[i] = rd();
        for (int i = 0; i < 3; i++) t->op_rgb[i] = rd();
        for (int i = 0; i < 3; i++) t->op_alpha[i] = rd();
        t->rgb_scale = (int)rd();
        t->alpha_scale = (int)rd();
        for (int c = 0; c < 4; c++) t->env_color[c] = rdf();
    }
    s.color_sum = (int)rd();
    s.primary_uniform = (int)rd();
    s.fog_mode = rd();
    s.fog_start = rdf();
    s.fog_end = rdf();
    s.fog_density = rdf();
    for (int c = 0; c < 4; c++) s.fog_color[c] = rdf();
    int no_rules = (int)rd();
    uint32_t n = rd();
    /* the model caches the variable in a static on first use: build one program per mode */
    static int mode_seen = -1;
    if (mode_seen >= 0 && mode_seen != no_rules) exit(4);
    mode_seen = no_rules;
    g_no_rules = no_rules;
    te_build(&prog, &s);
    if (prog.d.nn >= TE_MAXN) exit(5);
    static float val[TE_MAXN];
    static unsigned char done[TE_MAXN];
    for (uint32_t k = 0; k < n; k++) {
        te_inputs in;
        memset(&in, 0, sizeof in);
        float prim[4], sec[3], fogc, tex[8][4];
        for (int c = 0; c < 4; c++) prim[c] = rdf();
        for (int c = 0; c < 3; c++) sec[c] = rdf();
        fogc = rdf();
        for (int u = 0; u < 8; u++) for (int c = 0; c < 4; c++) tex[u][c] = rdf();
        /* as te_eval, with the texels given as floats */
        for (int u = 0; u < s.nunits; u++)
            for (int c = 0; c < 4; c++) {
                in.tex[u * 4 + c] = tex[u][c];
                in.env[u * 4 + c] = clamp01(s.unit[u].env_color[c]);
            }
        for (int c = 0; c < 4; c++) in.prim[c] = in.prim[4 + c] = prim[c];
        for (int c = 0; c < 3; c++) { in.sec[c] = sec[c]; in.fogcol[c] = clamp01(s.fog_color[c]); }
        in.fogc = fogc;
        te_fog_params(&s, in.fogp);
        memset(done, 0, (size_t)prog.d.nn);
        for (int c = 0; c < 4; c++) wrf(te_eval_node(&prog.d, prog.d.out[c], val, done, &in));
    }
}

static void vertex(void) {
    uint32_t n = rd();
    for (uint32_t k = 0; k < n; k++) {
        int src = (int)rd(), eye = (int)rd();
        float mv[16], obj[4];
        for (int i = 0; i < 16; i++) mv[i] = rdf();
        for (int i = 0; i < 4; i++) obj[i] = rdf();
        float attr = rdf();
        wrf(fog_vertex(src, mv, obj, eye, attr));
    }
}

int main(void) {
    for (;;) {
        uint32_t req = rd();
        if (req == 0) return 0;
        if (req == 1) program();
        else if (req == 2) vertex();
        else if (req == 3) {
            uint32_t n = rd();
            for (uint32_t k = 0; k < n; k++) { float x = rdf(); wrf(lp_exp2(x)); wrf(fog_exp2(x)); }
        } else if (req == 4) {
            te_state s;
            memset(&s, 0, sizeof s);
            s.fog_start = rdf(); s.fog_end = rdf(); s.fog_density = rdf();
            float p[4];
            te_fog_params(&s, p);
            for (int i = 0; i < 4; i++) wrf(p[i]);
        } else return 6;
        fflush(stdout);
    }
}
