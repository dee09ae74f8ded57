/* run: gcc -O1 -ffp-contract=off -o val_texenv val_texenv.c -lOSMesa -lGL -lm && LP_NUM_THREADS=0 ./val_texenv [ncases] [seed] [flags] > val_texenv.out
 * flags: 'F' GL_FLOAT colour buffer, compare float bit patterns; 'v' verbose mismatches, 'l' legacy modes only, 'c' combine only, 'f' force fog, 'n' no fog/colour sum,
 *        'b' OSMESA_BGRA buffer with no depth buffer (checks llvmpipe's linear/blit paths stay out), 'd N' dump case N
 * Random texture-environment states on 1..8 units, 64 flat-shaded 4x4-pixel quads per state, each quad with its own
 * texel per unit (4x4 textures, texcoords at texel centres), primary/secondary colour and fog coordinate; compares the
 * RGBA8 result with ref_texenv.c. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>
#include "ref_texenv.c"

static unsigned rng_state = 1;
static unsigned rnd(void) { rng_state = rng_state * 1103515245u + 12345u; return (rng_state >> 8) & 0xffffff; }
static int ri(int n) { return (int)(rnd() % (unsigned)n); }
static float rf(void) { return (float)rnd() / 16777216.0f; }
static float rcolor(void) {   /* mix of k/255, arbitrary floats, exact 0/1, out-of-range */
    switch (ri(8)) {
    case 0: return 0.0f; case 1: return 1.0f;
    case 2: case 3: return ri(256) / 255.0f;
    case 4: return rf() * 1.6f - 0.3f;
    default: return rf();
    }
}
static const unsigned fmts[6] = {GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA};
static const unsigned legacy[5] = {GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD};
static const unsigned crgb[8] = {GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_INTERPOLATE, GL_SUBTRACT, GL_DOT3_RGB, GL_DOT3_RGBA};
static const unsigned ops_rgb[4] = {GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA};
static const char *nm(unsigned e) {
    switch (e) {
    case GL_REPLACE: return "REPLACE"; case GL_MODULATE: return "MODULATE"; case GL_DECAL: return "DECAL";
    case GL_BLEND: return "BLEND"; case GL_ADD: return "ADD"; case GL_COMBINE: return "COMBINE";
    case GL_ADD_SIGNED: return "ADD_SIGNED"; case GL_INTERPOLATE: return "INTERPOLATE"; case GL_SUBTRACT: return "SUBTRACT";
    case GL_DOT3_RGB: return "DOT3_RGB"; case GL_DOT3_RGBA: return "DOT3_RGBA";
    case GL_TEXTURE: return "TEX"; case GL_CONSTANT: return "CONST"; case GL_PRIMARY_COLOR: return "PRIM"; case GL_PREVIOUS: return "PREV";
    case GL_SRC_COLOR: return "C"; case GL_ONE_MINUS_SRC_COLOR: return "1-C"; case GL_SRC_ALPHA: return "A"; case GL_ONE_MINUS_SRC_ALPHA: return "1-A";
    case GL_ALPHA: return "ALPHA"; case GL_LUMINANCE: return "LUM"; case GL_LUMINANCE_ALPHA: return "LUM_A"; case GL_INTENSITY: return "INT";
    case GL_RGB: return "RGB"; case GL_RGBA: return "RGBA"; case GL_LINEAR: return "LINEAR"; case GL_EXP: return "EXP"; case GL_EXP2: return "EXP2";
    }
    static char b[8][16]; static int k; k = (k + 1) & 7;
    if (e >= GL_TEXTURE0 && e < GL_TEXTURE0 + 8) { snprintf(b[k], 16, "TEX%u", e - GL_TEXTURE0); return b[k]; }
    snprintf(b[k], 16, "0x%x", e); return b[k];
}
static void print_state(const te_state *s) {
    for (int u = 0; u < s->nunits; u++) {
        const te_unit *t = &s->unit[u];
        printf("   unit%d %s %s %s", u, t->enabled ? "on" : "off", nm(t->base_format), nm(t->env_mode));
        if (t->env_mode == GL_COMBINE) {
            printf(" rgb=%s(", nm(t->combine_rgb));
            for (int i = 0; i < 3; i++) printf("%s:%s%s", nm(t->src_rgb[i]), nm(t->op_rgb[i]), i < 2 ? "," : "");
            printf(") a=%s(", nm(t->combine_alpha));
            for (int i = 0; i < 3; i++) printf("%s:%s%s", nm(t->src_alpha[i]), nm(t->op_alpha[i]), i < 2 ? "," : "");
            printf(") scale %d/%d", t->rgb_scale, t->alpha_scale);
        }
        printf(" envc %g %g %g %g\n", t->env_color[0], t->env_color[1], t->env_color[2], t->env_color[3]);
    }
    printf("   colorsum %d fog %s start %g end %g dens %g col %g %g %g\n", s->color_sum, s->fog_mode ? nm(s->fog_mode) : "off",
           s->fog_start, s->fog_end, s->fog_density, s->fog_color[0], s->fog_color[1], s->fog_color[2]);
}

#define W 32
#define H 32
#define NQ 64
int main(int argc, char **argv) {
    int ncases = argc > 1 ? atoi(argv[1]) : 500;
    rng_state = argc > 2 ? (unsigned)atoi(argv[2]) : 1;
    const char *fl = argc > 3 ? argv[3] : "";
    int verbose = !!strchr(fl, 'v'), only_legacy = !!strchr(fl, 'l'), only_comb = !!strchr(fl, 'c');
    int force_fog = !!strchr(fl, 'f'), nofog = !!strchr(fl, 'n'), bgra = !!strchr(fl, 'b'), flt = !!strchr(fl, 'F');
    int dump = argc > 4 ? atoi(argv[4]) : -1;
    if (bgra) {
        g_ctx = OSMesaCreateContextExt(OSMESA_BGRA, 0, 0, 0, NULL);
        g_buf = calloc(W * H, 4); g_w = W; g_h = H; g_type = GL_UNSIGNED_BYTE;
        OSMesaMakeCurrent(g_ctx, g_buf, GL_UNSIGNED_BYTE, W, H);
    } else ctx_open(W, H, flt ? GL_FLOAT : GL_UNSIGNED_BYTE);
    GLint maxu; glGetIntegerv(GL_MAX_TEXTURE_UNITS, &maxu);
    printf("renderer %s, GL_MAX_TEXTURE_UNITS %d, buffer %s\n", drv_name(), maxu, bgra ? "BGRA no depth" : flt ? "RGBA32F (float bits compared)" : "RGBA + Z24S8");
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glShadeModel(GL_FLAT);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    GLuint tex[8]; glGenTextures(8, tex);
    long npx = 0, nexact = 0, nbad_case = 0; int worst = 0;
    static unsigned char texdata[8][16][4];
    for (int cs = 0; cs < ncases; cs++) {
        te_state s; memset(&s, 0, sizeof s);
        s.nunits = ri(4) == 0 ? 1 + ri(8) : 1 + ri(3);
        if (s.nunits > maxu) s.nunits = maxu;
        for (int u = 0; u < 8; u++) {
            glActiveTexture(GL_TEXTURE0 + u);
            glDisable(GL_TEXTURE_2D);
        }
        int ena[8], inca[8], nok = 0, okl[8];
        for (int u = 0; u < s.nunits; u++) {
            ena[u] = ri(10) != 0; inca[u] = ena[u] && ri(12) == 0;
            if (ena[u] && !inca[u]) okl[nok++] = u;
        }
        for (int u = 0; u < s.nunits; u++) {
            te_unit *t = &s.unit[u];
            int en = ena[u], incomplete = inca[u];
            t->enabled = en && !incomplete;
            t->base_format = fmts[ri(6)];
            int comb = only_legacy ? 0 : only_comb ? 1 : ri(2);
            t->env_mode = comb ? GL_COMBINE : legacy[ri(5)];
            t->combine_rgb = crgb[ri(8)];
            t->combine_alpha = crgb[ri(6)];
            for (int i = 0; i < 3; i++) {
                unsigned srcs[5] = {GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS, nok ? GL_TEXTURE0 + okl[ri(nok)] : GL_TEXTURE}; /* crossbar to a disabled unit is undefined: p_dummy */
                t->src_rgb[i] = srcs[ri(5)]; t->src_alpha[i] = srcs[ri(5)];
                t->op_rgb[i] = ops_rgb[ri(4)]; t->op_alpha[i] = ops_rgb[2 + ri(2)];
            }
            int sc[3] = {1, 2, 4};
            t->rgb_scale = ri(2) ? 1 : sc[ri(3)]; t->alpha_scale = ri(2) ? 1 : sc[ri(3)];
            for (int c = 0; c < 4; c++) t->env_color[c] = rcolor();
            for (int k = 0; k < 16; k++) for (int c = 0; c < 4; c++) texdata[u][k][c] = (unsigned char)ri(256);
            glActiveTexture(GL_TEXTURE0 + u);
            glBindTexture(GL_TEXTURE_2D, tex[u]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, incomplete ? GL_NEAREST_MIPMAP_NEAREST : GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            glTexImage2D(GL_TEXTURE_2D, 0, t->base_format, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texdata[u]);
            if (en) glEnable(GL_TEXTURE_2D);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, t->env_mode);
            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, t->combine_rgb);
            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, t->combine_alpha);
            for (int i = 0; i < 3; i++) {
                glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB + i, t->src_rgb[i]);
                glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA + i, t->src_alpha[i]);
                glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB + i, t->op_rgb[i]);
                glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA + i, t->op_alpha[i]);
            }
            glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, (float)t->rgb_scale);
            glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, (float)t->alpha_scale);
            glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, t->env_color);
        }
        check_err("state");
        s.color_sum = nofog ? 0 : ri(2);
        s.fog_mode = nofog ? 0 : (force_fog || ri(2)) ? (unsigned[]){GL_LINEAR, GL_EXP, GL_EXP2}[ri(3)] : 0;
        s.fog_start = rf() * 4 - 1; s.fog_end = ri(8) == 0 ? s.fog_start : rf() * 8 - 1;
        s.fog_density = rf() * 2;
        for (int c = 0; c < 4; c++) s.fog_color[c] = rcolor();
        if (s.color_sum) glEnable(GL_COLOR_SUM); else glDisable(GL_COLOR_SUM);
        if (s.fog_mode) { glEnable(GL_FOG); glFogi(GL_FOG_MODE, s.fog_mode); } else glDisable(GL_FOG);
        glFogf(GL_FOG_START, s.fog_start); glFogf(GL_FOG_END, s.fog_end); glFogf(GL_FOG_DENSITY, s.fog_density);
        glFogfv(GL_FOG_COLOR, s.fog_color);
        /* per-quad inputs */
        float prim[NQ][4], sec[NQ][3], fogc[NQ]; int tsel[NQ][8];
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_QUADS);
        for (int q = 0; q < NQ; q++) {
            for (int c = 0; c < 4; c++) prim[q][c] = rcolor();
            for (int c = 0; c < 3; c++) sec[q][c] = rcolor();
            fogc[q] = ri(6) == 0 ? -rf() * 6 : rf() * 8 - 1;
            for (int u = 0; u < 8; u++) tsel[q][u] = ri(16);
            float x0 = (q % 8) * 4, y0 = (q / 8) * 4;
            float vx[4] = {x0, x0 + 4, x0 + 4, x0}, vy[4] = {y0, y0, y0 + 4, y0 + 4};
            for (int v = 0; v < 4; v++) {
                glColor4fv(prim[q]);
                glSecondaryColor3fv(sec[q]);
                glFogCoordf(fogc[q]);
                for (int u = 0; u < s.nunits; u++)
                    glMultiTexCoord2f(GL_TEXTURE0 + u, ((tsel[q][u] & 3) + 0.5f) / 4, ((tsel[q][u] >> 2) + 0.5f) / 4);
                glVertex2f(vx[v], vy[v]);
            }
        }
        glEnd();
        if (cs == dump) { glFinish(); print_state(&s); te_prog pp; te_build(&pp, &s); te_print(&pp); }
        static unsigned char img[W * H * 4]; static float imgf[W * H * 4];
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, img);
        if (flt) glReadPixels(0, 0, W, H, GL_RGBA, GL_FLOAT, imgf);
        s.float_buffer = 0;   /* fragment colour clamping is on even for the float buffer (observed): constants clamped */
        te_prog prog; te_build(&prog, &s);
        int bad_here = 0;
        for (int q = 0; q < NQ; q++) {
            unsigned char tx[8][4];
            for (int u = 0; u < 8; u++) memcpy(tx[u], texdata[u][tsel[q][u]], 4);
            float pc[4], f[4], sc3[3];
            for (int c = 0; c < 4; c++) pc[c] = clamp01(prim[q][c]);
            for (int c = 0; c < 3; c++) sc3[c] = clamp01(sec[q][c]);
            te_eval(&prog, &s, tx, pc, sc3, fabsf(fogc[q]), f);
            unsigned char e[4]; for (int c = 0; c < 4; c++) e[c] = te_unorm8(f[c]);
            int x = (q % 8) * 4 + 1, y = (q / 8) * 4 + 1;
            unsigned char *g = img + (y * W + x) * 4;
            int d = 0; for (int c = 0; c < 4; c++) { int dd = abs(g[c] - e[c]); if (dd > d) d = dd; }
            if (flt) { const float *gf = imgf + (y * W + x) * 4; d = 0;
                for (int c = 0; c < 4; c++) { float fc = clamp01(f[c]); if (memcmp(&gf[c], &fc, 4) && !(gf[c] == 0 && fc == 0)) d = 1; }
                if (d && verbose && bad_here < 3) printf("   float got %.9g %.9g %.9g %.9g\n", gf[0], gf[1], gf[2], gf[3]); }
            npx++;
            if (d == 0) nexact++;
            else {
                if (d > worst) worst = d;
                if (verbose && bad_here < 3) {
                    if (!bad_here) { printf("case %d:\n", cs); print_state(&s); }
                    printf("   q%d prim %.9g %.9g %.9g %.9g sec %.9g %.9g %.9g fogc %.9g\n     got %d %d %d %d  model %d %d %d %d (float %.9g %.9g %.9g %.9g)\n",
                           q, pc[0], pc[1], pc[2], pc[3], sc3[0], sc3[1], sc3[2], fabsf(fogc[q]),
                           g[0], g[1], g[2], g[3], e[0], e[1], e[2], e[3], f[0], f[1], f[2], f[3]);
                    for (int u = 0; u < s.nunits; u++) printf("     texel%d %d %d %d %d\n", u, tx[u][0], tx[u][1], tx[u][2], tx[u][3]);
                }
                bad_here++;
            }
        }
        if (bad_here) nbad_case++;
    }
    printf("pixels %ld, bit-exact %ld (%.4f%%), cases with a mismatch %ld/%d, worst channel error %d\n",
           npx, nexact, 100.0 * nexact / npx, nbad_case, ncases, worst);
    return 0;
}
