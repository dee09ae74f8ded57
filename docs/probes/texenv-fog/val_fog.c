/* run: gcc -O1 -ffp-contract=off -o val_fog val_fog.c -lOSMesa -lGL -lm && LP_NUM_THREADS=0 ./val_fog [nstates] [ntris] [seed] [v] > val_fog.out
 * Part A: GL_POINTS (no interpolation) under random modelview matrices: per-vertex fog coordinate for every
 *         source/distance mode, with and without eye-space lighting (positional light with zero contributions,
 *         GL_COLOR_MATERIAL(GL_EMISSION) so the lit colour equals glColor), all fog modes, random parameters.
 * Part B: random perspective triangles (clip w 0.6..3), fog coordinate interpolated, every pixel whose centre is
 *         clearly inside compared with ref_fog.c (planes exactly as llvmpipe evaluates them). GL_FLAT colour. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>
#include "ref_fog.c"
#ifndef GL_FOG_DISTANCE_MODE_NV
#define GL_FOG_DISTANCE_MODE_NV 0x855A
#define GL_EYE_RADIAL_NV 0x855B
#define GL_EYE_PLANE_ABSOLUTE_NV 0x855C
#endif
static unsigned rs = 1;
static unsigned rnd(void) { rs = rs * 1103515245u + 12345u; return (rs >> 8) & 0xffffff; }
static int ri(int n) { return (int)(rnd() % (unsigned)n); }
static float rf(void) { return (float)rnd() / 16777216.0f; }
#define W 64
#define H 64
static const unsigned modes[3] = {GL_LINEAR, GL_EXP, GL_EXP2};
static const char *srcname[4] = {"FOG_COORD", "DEPTH(abs z)", "DEPTH(EYE_PLANE signed z)", "DEPTH(EYE_RADIAL)"};

static void random_fog(fog_params *p) {
    p->mode = modes[ri(3)];
    p->start = rf() * 6 - 2; p->end = ri(10) == 0 ? p->start : rf() * 16 - 2;
    p->density = rf() * (ri(2) ? 0.5f : 3.0f);
    for (int c = 0; c < 4; c++) p->color[c] = ri(6) == 0 ? rf() * 1.6f - 0.3f : rf();
    glFogi(GL_FOG_MODE, p->mode); glFogf(GL_FOG_START, p->start); glFogf(GL_FOG_END, p->end);
    glFogf(GL_FOG_DENSITY, p->density); glFogfv(GL_FOG_COLOR, p->color);
}
static void set_src(int src) {
    glFogi(GL_FOG_COORD_SRC, src == FOGSRC_COORD ? GL_FOG_COORD : GL_FRAGMENT_DEPTH);
    glFogi(GL_FOG_DISTANCE_MODE_NV, src == FOGSRC_DEPTH_SIGNED ? GL_EYE_PLANE : src == FOGSRC_DEPTH_RADIAL ? GL_EYE_RADIAL_NV : GL_EYE_PLANE_ABSOLUTE_NV);
}
static int inv4(const double m[16], double o[16]) {   /* general 4x4 inverse (column-major), for placing points */
    double a[4][8];
    for (int r = 0; r < 4; r++) for (int c = 0; c < 4; c++) { a[r][c] = m[c * 4 + r]; a[r][c + 4] = r == c; }
    for (int c = 0; c < 4; c++) {
        int p = c; for (int r = c + 1; r < 4; r++) if (fabs(a[r][c]) > fabs(a[p][c])) p = r;
        if (fabs(a[p][c]) < 1e-12) return 0;
        for (int k = 0; k < 8; k++) { double t = a[c][k]; a[c][k] = a[p][k]; a[p][k] = t; }
        double d = a[c][c]; for (int k = 0; k < 8; k++) a[c][k] /= d;
        for (int r = 0; r < 4; r++) if (r != c) { double f = a[r][c]; for (int k = 0; k < 8; k++) a[r][k] -= f * a[c][k]; }
    }
    for (int r = 0; r < 4; r++) for (int c = 0; c < 4; c++) o[c * 4 + r] = a[r][c + 4];
    return 1;
}

int main(int argc, char **argv) {
    int nstates = argc > 1 ? atoi(argv[1]) : 200, ntris = argc > 2 ? atoi(argv[2]) : 500;
    rs = argc > 3 ? (unsigned)atoi(argv[3]) : 1;
    int verbose = argc > 4 && strchr(argv[4], 'v'), flt = argc > 4 && strchr(argv[4], 'f');
    ctx_open(W, H, flt ? GL_FLOAT : GL_UNSIGNED_BYTE);
    printf("colour buffer %s\n", flt ? "RGBA32F (comparing float bit patterns)" : "RGBA8");
    printf("renderer %s; NV_fog_distance %s\n", drv_name(), strstr((const char *)glGetString(GL_EXTENSIONS), "GL_NV_fog_distance") ? "yes" : "no");
    glEnable(GL_FOG);
    glShadeModel(GL_FLAT);
    static unsigned char img[W * H * 4]; static float imgf[W * H * 4];
    /* ---------------- Part A: points */
    long na[4][2] = {{0}}, ea[4][2] = {{0}}; int worstA = 0, missA = 0;
    for (int st = 0; st < nstates; st++) {
        int src = ri(4), lit = ri(2);
        fog_params fp; random_fog(&fp); set_src(src);
        glMatrixMode(GL_PROJECTION); glLoadIdentity(); glScalef(1, 1, 1.0f / 16);
        glMatrixMode(GL_MODELVIEW); glLoadIdentity();
        glTranslatef(rf() * 4 - 2, rf() * 4 - 2, rf() * 8 - 4);
        glRotatef(rf() * 360, rf() - 0.5f, rf() - 0.5f, rf() - 0.5f);
        glScalef(rf() * 2 + 0.2f, rf() * 2 + 0.2f, rf() * 2 + 0.2f);
        float mv[16]; glGetFloatv(GL_MODELVIEW_MATRIX, mv);
        double mvd[16], inv[16]; for (int k = 0; k < 16; k++) mvd[k] = mv[k];
        if (!inv4(mvd, inv)) continue;
        if (lit) {
            glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
            float zero[4] = {0, 0, 0, 1}, pos[4] = {1, 2, 3, 1};
            glLightfv(GL_LIGHT0, GL_AMBIENT, zero); glLightfv(GL_LIGHT0, GL_DIFFUSE, zero); glLightfv(GL_LIGHT0, GL_SPECULAR, zero);
            glLightfv(GL_LIGHT0, GL_POSITION, pos);        /* positional -> eye-space lighting */
            glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
            glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, zero); glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, zero);
                        glColorMaterial(GL_FRONT_AND_BACK, GL_EMISSION); glEnable(GL_COLOR_MATERIAL);
        } else { glDisable(GL_LIGHTING); glDisable(GL_COLOR_MATERIAL); }
        glClear(GL_COLOR_BUFFER_BIT);
        float obj[256][4], col[256][4], attr[256];
        glBegin(GL_POINTS);
        for (int k = 0; k < 256; k++) {
            int px = (k % 16) * 4 + 1, py = (k / 16) * 4 + 1;
            double e[4] = {(px + 0.5) / (W / 2) - 1, (py + 0.5) / (H / 2) - 1, rf() * 28 - 14, 1};
            for (int r = 0; r < 4; r++) obj[k][r] = (float)(inv[r] * e[0] + inv[4 + r] * e[1] + inv[8 + r] * e[2] + inv[12 + r] * e[3]);
            if (ri(3) == 0) { float sc = 0.5f + rf(); for (int r = 0; r < 4; r++) obj[k][r] *= sc; }   /* w != 1 */
            for (int c = 0; c < 4; c++) col[k][c] = rf();
            attr[k] = rf() * 24 - 8;
            glColor4fv(col[k]); glFogCoordf(attr[k]);
            glVertex4fv(obj[k]);
        }
        glEnd();
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, img); if (flt) glReadPixels(0, 0, W, H, GL_RGBA, GL_FLOAT, imgf);
        for (int k = 0; k < 256; k++) {
            int px = (k % 16) * 4 + 1, py = (k / 16) * 4 + 1;
            unsigned char *g = img + (py * W + px) * 4;
            if (flt ? !imgf[(py * W + px) * 4 + 3] && !imgf[(py * W + px) * 4] : (!g[0] && !g[1] && !g[2] && !g[3])) { missA++; continue; }   /* point moved to a neighbour pixel */
            /* eye position needed: lighting in eye space, or radial mode */
            float fc = fog_point(fog_vertex(src, mv, obj[k], lit || src == FOGSRC_DEPTH_RADIAL, attr[k]), obj[k][3]);
            float cc[4] = {col[k][0], col[k][1], col[k][2], lit ? 1.0f : col[k][3]};   /* lit alpha = diffuse alpha (1) */
            float o[4]; fog_apply(&fp, fc, cc, o);
            int d = 0; for (int c = 0; c < 4; c++) { int dd = abs(g[c] - fog_unorm8(o[c])); if (dd > d) d = dd; }
            if (flt) { const float *gf = imgf + (py * W + px) * 4; d = 0; for (int c = 0; c < 4; c++) if (gf[c] != o[c]) d = 1; }
            na[src][lit]++; if (!d) ea[src][lit]++; else if (d > worstA) worstA = d;
            if (d && verbose && flt) { const float *gf = imgf + (py * W + px) * 4; printf("Af st%d k%d src %d lit %d mode %x fogc %.9g col %.9g %.9g %.9g %.9g fogcol %.9g %.9g %.9g\n   got %.9g %.9g %.9g %.9g\n model %.9g %.9g %.9g %.9g  f=%.9g\n", st, k, src, lit, fp.mode, fc, cc[0], cc[1], cc[2], cc[3], fp.color[0], fp.color[1], fp.color[2], gf[0], gf[1], gf[2], gf[3], o[0], o[1], o[2], o[3], fog_factor(&fp, fc)); }
            else if (d && verbose) printf("A st%d k%d src %s lit %d fogc %.9g got %d %d %d model %d %d %d\n", st, k, srcname[src], lit, fc,
                                     g[0], g[1], g[2], fog_unorm8(o[0]), fog_unorm8(o[1]), fog_unorm8(o[2]));
        }
        glDisable(GL_LIGHTING); glDisable(GL_COLOR_MATERIAL);
    }
    printf("Part A (points, per-vertex fog coordinate; random MV incl. w != 1)\n");
    for (int s = 0; s < 4; s++) for (int l = 0; l < 2; l++)
        printf("  %-26s lighting %-3s: %ld/%ld exact\n", srcname[s], l ? "on" : "off", ea[s][l], na[s][l]);
    printf("  worst channel error %d; points not found at their pixel %d\n", worstA, missA);

    /* ---------------- Part B: triangles */
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glScalef(1, 1, 1.0f / 16);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    float ident[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    float mvp[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1.0f / 16, 0, 0, 0, 0, 1};
    long nb[4] = {0}, eb[4] = {0}; int worstB = 0;
    for (int t = 0; t < ntris; t++) {
        int src = ri(4);
        fog_params fp; random_fog(&fp); set_src(src);
        float obj[3][4], attr[3], col[4];
        for (int c = 0; c < 4; c++) col[c] = rf();
        for (int v = 0; v < 3; v++) {
            float w = 0.6f + rf() * 2.4f;
            obj[v][0] = (rf() * 1.98f - 0.99f) * w; obj[v][1] = (rf() * 1.98f - 0.99f) * w;   /* no clipping */
            obj[v][2] = rf() * 16 - 8; obj[v][3] = w;
            attr[v] = rf() * 24 - 8;
        }
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_TRIANGLES);
        for (int v = 0; v < 3; v++) { glColor4fv(col); glFogCoordf(attr[v]); glVertex4fv(obj[v]); }
        glEnd();
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, img); if (flt) glReadPixels(0, 0, W, H, GL_RGBA, GL_FLOAT, imgf);
        fog_winpos wp[3]; float fcv[3];
        for (int v = 0; v < 3; v++) {
            float clip[4]; fog_clip(mvp, obj[v], clip);
            wp[v] = fog_window(clip, W, H);
            fcv[v] = fog_vertex(src, ident, obj[v], src == FOGSRC_DEPTH_RADIAL, attr[v]);
        }
        /* window-space orientation (y up) */
        float ax = wp[1].x - wp[0].x, ay = -(wp[1].yd - wp[0].yd), bx = wp[2].x - wp[0].x, by = -(wp[2].yd - wp[0].yd);
        float area = ax * by - ay * bx; int ccw = area > 0;
        if (fabsf(area) < 4) continue;
        for (int y = 0; y < H; y++) for (int x = 0; x < W; x++) {
            float cx = x + 0.5f, cyd = (H - 1 - y) + 0.5f; int inside = 1;
            for (int e = 0; e < 3; e++) {   /* y-down edge test with a margin, both windings */
                const fog_winpos *p = &wp[e], *q = &wp[(e + 1) % 3];
                float ed = (q->x - p->x) * (cyd - p->yd) - (q->yd - p->yd) * (cx - p->x);
                float len = hypotf(q->x - p->x, q->yd - p->yd);
                if ((ccw ? -ed : ed) < 0.05f * len) inside = 0;
            }
            if (!inside) continue;
            float fc = fog_interp(wp, ccw, fcv, x, y, H);
            float o[4]; fog_apply(&fp, fc, col, o);
            unsigned char *g = img + (y * W + x) * 4;
            int d = 0; for (int c = 0; c < 4; c++) { int dd = abs(g[c] - fog_unorm8(o[c])); if (dd > d) d = dd; }
            if (flt) { const float *gf = imgf + (y * W + x) * 4; d = 0; for (int c = 0; c < 4; c++) if (gf[c] != o[c]) d = 1; }
            nb[src]++; if (!d) eb[src]++; else if (d > worstB) worstB = d;
            if (d && verbose && flt) {
                const float *gf = imgf + (y * W + x) * 4; int found = -999; float t = fc; for (int k = 0; k < 64; k++) t = nextafterf(t, -1e9f);
                for (int k = -64; k <= 64; k++, t = nextafterf(t, 1e9f)) { float oo[4]; fog_apply(&fp, t, col, oo); if (oo[0] == gf[0] && oo[1] == gf[1] && oo[2] == gf[2]) { found = k; break; } }
                printf("Bf (%d,%d) src %d fogc %.9g: a fogc %d ulp away reproduces rgb; alpha got %.9g model %.9g\n", x, y, src, fc, found, gf[3], o[3]);
            } else if (d && verbose) printf("B t%d (%d,%d) src %s fogc %.9g got %d %d %d model %d %d %d\n", t, x, y, srcname[src], fc,
                                     g[0], g[1], g[2], fog_unorm8(o[0]), fog_unorm8(o[1]), fog_unorm8(o[2]));
        }
    }
    printf("Part B (perspective triangles, interpolated fog coordinate, GL_FLAT colour)\n");
    for (int s = 0; s < 4; s++) printf("  %-26s: %ld/%ld pixels exact\n", srcname[s], eb[s], nb[s]);
    printf("  worst channel error %d\n", worstB);
    fflush(stdout);
    return 0;
}
