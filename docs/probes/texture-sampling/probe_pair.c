/* probe_pair.c - how llvmpipe's SoA path picks MIN vs MAG filter per quad when MIN_FILTER != MAG_FILTER.
 * 2x1 texture (texel 0 red, texel 1 green), border colour blue, WRAP_S = GL_CLAMP (forces the SoA path),
 * MIN = NEAREST, MAG = LINEAR, s = -0.25 everywhere (so s*2 clamps to 0):
 *   true NEAREST -> red, LINEAR -> (red+blue)/2, "NEAREST emulated with linear weights" -> blue.
 * t varies with perspective so rho crosses 1 inside the triangle.  Prints a map, one character per quad:
 *   r = red (nearest), b = blue (emulated nearest), m = mix (linear), . = uncovered quad
 * followed by the model's per-quad minification decision (+ = rho^2 > 1).
 * build: gcc -O1 -ffp-contract=off -o probe_pair probe_pair.c -lOSMesa -lGL -lm
 * run:   MESA_SHADER_CACHE_DISABLE=true LP_NUM_THREADS=0 ./probe_pair > probe_pair.out; (./probe_pair 1 = MIN LINEAR, MAG NEAREST) */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "lp_interp.h"

#define W 64
#define H 64
int main(int argc, char **argv)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    unsigned char *buf = calloc(W * H, 4), img[W * H * 4], cov[W * H * 4];
    OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H);
    glViewport(0, 0, W, H);
    int TW = getenv("TW") ? atoi(getenv("TW")) : 2;
    unsigned char tex[64 * 4];
    for (int i = 0; i < TW; i++) { tex[i * 4] = i ? 0 : 255; tex[i * 4 + 1] = i ? 255 : 0; tex[i * 4 + 2] = 0; tex[i * 4 + 3] = 255; }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, TW, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, argc > 1 ? GL_LINEAR : GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, argc > 1 ? GL_NEAREST : GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    float bc[4] = { 0, 0, 1, 1 };
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bc);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    unsigned rs = 12345;
#define RND() (rs = rs * 1103515245u + 12345u, (float)((rs >> 8) & 0xffffff) / 16777216.0f)
    long tab[2][2][2][4];   /* [own+][x-partner+][y-partner+][r,b,m,other] */
    memset(tab, 0, sizeof tab);
    int ntri = argc > 2 ? atoi(argv[2]) : 400;
    for (int it = 0; it < ntri; it++) {
        float clip[3][4], tcv[3][8];
        for (int i = 0; i < 3; i++) {
            float w = 0.3f + 2.7f * RND();
            clip[i][0] = (RND() * 2 - 1) * w; clip[i][1] = (RND() * 2 - 1) * w; clip[i][2] = 0; clip[i][3] = w;
            float q = getenv("PROJ") ? 0.4f + 2.0f * RND() : 1.0f;
            float toff = getenv("TOFF") ? (float)atof(getenv("TOFF")) : 0.0f;
            float soff = getenv("SOFF") ? (float)atof(getenv("SOFF")) : -0.25f, ssc = getenv("SSC") ? (float)atof(getenv("SSC")) : 0.0f;
            tcv[i][0] = (soff + ssc * (RND() * 2 - 1)) * q; tcv[i][1] = (toff + (RND() * 2 - 1) * 40.0f) * q; tcv[i][2] = 0; tcv[i][3] = q;
        }
        glClear(GL_COLOR_BUFFER_BIT);
        glEnable(GL_TEXTURE_2D);
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < 3; i++) { glTexCoord4fv(tcv[i]); glVertex4fv(clip[i]); }
        glEnd();
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glDisable(GL_TEXTURE_2D);
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < 3; i++) glVertex4fv(clip[i]);
        glEnd();
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, cov);
        lpi_winpos wp[3];
        for (int i = 0; i < 3; i++) wp[i] = lpi_window(clip[i], W, H);
        lpi_tri tri;
        if (!lpi_setup(&tri, wp, H)) continue;
        float planes[8][3];
        lpi_persp_planes(&tri, wp, 4, tcv, planes);
        int sign[H / 2][W / 2];
        for (int qy = 0; qy < H; qy += 2)
            for (int qx = 0; qx < W; qx += 2) {
                float tc[4][8];
                for (int p = 0; p < 4; p++) lpi_eval_persp(&tri, 4, planes, qx + (p & 1), qy + (p >> 1), tc[p]);
                float t0 = tc[0][1] * (1.0f / tc[0][3]), t1 = tc[1][1] * (1.0f / tc[1][3]), t2 = tc[2][1] * (1.0f / tc[2][3]);
                float s0 = tc[0][0] * (1.0f / tc[0][3]), s1 = tc[1][0] * (1.0f / tc[1][3]), s2 = tc[2][0] * (1.0f / tc[2][3]);
                float dx = (t1 - t0), dy = (t2 - t0), sx = (s1 - s0) * (float)TW, sy = (s2 - s0) * (float)TW;
                float rx = sx * sx + dx * dx, ry = sy * sy + dy * dy;
                float r2 = rx > ry ? rx : ry;   /* w = 2, h = 1 */
                sign[qy / 2][qx / 2] = r2 > 1.0f;
            }
        for (int qy = 0; qy < H; qy += 2)
            for (int qx = 0; qx < W; qx += 2) {
                int cls = -1;
                for (int p = 0; p < 4; p++) {
                    int x = qx + (p & 1), y = H - 1 - (qy + (p >> 1));
                    if (!cov[(y * W + x) * 4]) continue;
                    const unsigned char *g = &img[(y * W + x) * 4];
                    cls = g[0] > 200 && g[2] < 50 ? 0 : (g[2] > 200 && g[0] < 50 ? 1 : (g[1] < 50 && g[0] > 60 && g[2] > 60 ? 2 : 3));
                }
                if (cls < 0) continue;
                int own = sign[qy / 2][qx / 2], px = sign[qy / 2][(qx ^ 2) / 2], py = sign[(qy ^ 2) / 2][qx / 2];
                tab[own][px][py][cls]++;
            }
    }
    printf("%s: per covered quad, model rho^2>1 of (own, x^2 partner, y^2 partner) -> llvmpipe result counts\n",
           argc > 1 ? "MIN=LINEAR MAG=NEAREST" : "MIN=NEAREST MAG=LINEAR");
    printf("own xp yp : nearest(red) emulated(blue) linear(mix) other\n");
    for (int o = 0; o < 2; o++) for (int a2 = 0; a2 < 2; a2++) for (int b2 = 0; b2 < 2; b2++)
        printf(" %d   %d  %d : %8ld %8ld %8ld %8ld\n", o, a2, b2, tab[o][a2][b2][0], tab[o][a2][b2][1], tab[o][a2][b2][2], tab[o][a2][b2][3]);
    return 0;
}
