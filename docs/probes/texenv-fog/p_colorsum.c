/* run: gcc -O1 -ffp-contract=off -o p_colorsum p_colorsum.c -lOSMesa -lGL -lm && LP_NUM_THREADS=0 ./p_colorsum > p_colorsum.out
 * Colour sum, two-sided lighting, flat shading and GL_FOG_HINT with texturing (GL_MODULATE, 1x1 RGBA texture).
 * Lit colours are made exact: emission-only primary (scene ambient 0), one directional light at +z with
 * diffuse/ambient 0 and specular 1, shininess 0 (spec factor 1 when N.L > 0). Normal (0,0,-1): the front side gets no
 * specular, the back side (normal flipped) gets the back specular. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>
#include "ref_texenv.c"
#define W 16
static unsigned char img[W * W * 4];
static int ok = 0, bad = 0;
static void check(const char *what, int x, int y, const float expect[4]) {
    glReadPixels(0, 0, W, W, GL_RGBA, GL_UNSIGNED_BYTE, img);
    unsigned char *g = img + (y * W + x) * 4, e[4];
    for (int c = 0; c < 4; c++) e[c] = te_unorm8(expect[c]);
    int same = !memcmp(g, e, 4);
    same ? ok++ : bad++;
    printf("%-62s got %3d %3d %3d %3d  expected %3d %3d %3d %3d  %s\n", what, g[0], g[1], g[2], g[3], e[0], e[1], e[2], e[3], same ? "ok" : "MISMATCH");
}
static void tri(int ccw, float x0, float y0) {   /* a triangle covering pixel (x0+1, y0+1) */
    float v[3][2] = {{x0, y0}, {x0 + 6, y0}, {x0, y0 + 6}};
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 3; i++) { int k = ccw ? i : (i == 1 ? 2 : i == 2 ? 1 : 0); glTexCoord2f(0.5f, 0.5f); glVertex2fv(v[k]); }
    glEnd();
}
int main(void) {
    ctx_open(W, W, GL_UNSIGNED_BYTE);
    glMatrixMode(GL_PROJECTION); glOrtho(0, W, 0, W, -1, 1); glMatrixMode(GL_MODELVIEW);
    unsigned char t[4] = {200, 150, 100, 250};
    float tf[4]; for (int c = 0; c < 4; c++) tf[c] = t[c] * (1.0f / 255.0f);
    GLuint tx; glGenTextures(1, &tx); glBindTexture(GL_TEXTURE_2D, tx);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
    glEnable(GL_TEXTURE_2D); glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    /* lighting set-up */
    float zero[4] = {0, 0, 0, 1}, one[4] = {1, 1, 1, 1}, dir[4] = {0, 0, 1, 0};
    float eF[4] = {0.3f, 0.5f, 0.7f, 0.9f}, eB[4] = {0.6f, 0.2f, 0.4f, 0.8f};
    float sF[4] = {0.25f, 0.125f, 0.5f, 0.5f}, sB[4] = {0.1f, 0.3f, 0.2f, 0.35f};
    float dF[4] = {0, 0, 0, 0.9f}, dB[4] = {0, 0, 0, 0.8f};          /* lit alpha = diffuse alpha */
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glLightfv(GL_LIGHT0, GL_AMBIENT, zero); glLightfv(GL_LIGHT0, GL_DIFFUSE, zero); glLightfv(GL_LIGHT0, GL_SPECULAR, one);
    glLightfv(GL_LIGHT0, GL_POSITION, dir); glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_EMISSION, eF); glMaterialfv(GL_BACK, GL_EMISSION, eB);
    glMaterialfv(GL_FRONT, GL_SPECULAR, sF); glMaterialfv(GL_BACK, GL_SPECULAR, sB);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, dF); glMaterialfv(GL_BACK, GL_DIFFUSE, dB);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, zero); glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0);
    glNormal3f(0, 0, -1);
    float e[4];
    /* 1. two-sided + separate specular, colour sum disabled: specular still added, after texturing */
    glEnable(GL_LIGHTING); glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR); glDisable(GL_COLOR_SUM);
    glClear(GL_COLOR_BUFFER_BIT); tri(1, 0, 0); tri(0, 8, 8);
    for (int c = 0; c < 4; c++) e[c] = tf[c] * eF[c];
    check("two-side, SEPARATE_SPECULAR, front: tex*emF (no spec)", 1, 1, e);
    for (int c = 0; c < 3; c++) e[c] = tf[c] * eB[c] + sB[c];
    e[3] = tf[3] * dB[3];
    check("two-side, SEPARATE_SPECULAR, back : tex*emB + specB", 9, 9, e);
    /* 2. single colour: specular folded into the primary before texturing */
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glClear(GL_COLOR_BUFFER_BIT); tri(0, 8, 8);
    for (int c = 0; c < 3; c++) e[c] = tf[c] * fminf(eB[c] + sB[c], 1.0f);
    e[3] = tf[3] * dB[3];
    check("two-side, SINGLE_COLOR, back: tex*(emB+specB)", 9, 9, e);
    /* 3. single colour + GL_COLOR_SUM enabled: what secondary colour is added? (vertex program writes none) */
    glEnable(GL_COLOR_SUM); glSecondaryColor3f(0.5f, 0.25f, 0.125f);
    glClear(GL_COLOR_BUFFER_BIT); tri(0, 8, 8);
    check("SINGLE_COLOR + GL_COLOR_SUM, back (expect +0)", 9, 9, e);
    glDisable(GL_COLOR_SUM);
    /* 4. two-side off: back face lit with the front material and the unflipped normal (no spec since N.L<0) */
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0); glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glClear(GL_COLOR_BUFFER_BIT); tri(0, 8, 8);
    for (int c = 0; c < 4; c++) e[c] = tf[c] * eF[c];
    check("one-sided, back face: front colour, no spec", 9, 9, e);
    glDisable(GL_LIGHTING);
    /* 5. lighting off + GL_COLOR_SUM: secondary RGB added after texturing, secondary alpha ignored */
    glEnable(GL_COLOR_SUM);
    float p[4] = {0.2f, 0.4f, 0.6f, 0.5f}, sc[4] = {0.3f, 0.1f, 0.7f, 1.0f};
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 3; i++) { glColor4fv(p); glSecondaryColor3fv(sc); glTexCoord2f(0.5f, 0.5f); glVertex2f(i == 1 ? 6 : 0, i == 2 ? 6 : 0); }
    glEnd();
    for (int c = 0; c < 3; c++) e[c] = tf[c] * p[c] + sc[c];
    e[3] = tf[3] * p[3];
    check("lighting off, COLOR_SUM: tex*prim + sec (alpha untouched)", 1, 1, e);
    /* 6. flat shading: provoking (last) vertex's primary and secondary */
    glShadeModel(GL_FLAT);
    float pv[3][4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0.25f, 0.5f, 0.75f, 0.5f}}, sv[3][3] = {{0.5f, 0, 0}, {0, 0.5f, 0}, {0.125f, 0.0625f, 0.25f}};
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 3; i++) { glColor4fv(pv[i]); glSecondaryColor3fv(sv[i]); glTexCoord2f(0.5f, 0.5f); glVertex2f(i == 1 ? 6 : 0, i == 2 ? 6 : 0); }
    glEnd();
    for (int c = 0; c < 3; c++) e[c] = tf[c] * pv[2][c] + sv[2][c];
    e[3] = tf[3] * pv[2][3];
    check("GL_FLAT: tex*prim[v2] + sec[v2]", 1, 1, e);
    glShadeModel(GL_SMOOTH); glDisable(GL_COLOR_SUM);
    /* 7. GL_FOG_HINT has no effect */
    glEnable(GL_FOG); glFogi(GL_FOG_MODE, GL_EXP2); glFogf(GL_FOG_DENSITY, 0.7f); glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    static unsigned char a[W * W * 4], b[W * W * 4];
    for (int h = 0; h < 2; h++) {
        glHint(GL_FOG_HINT, h ? GL_NICEST : GL_FASTEST);
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < 3; i++) { glColor4fv(p); glFogCoordf(0.3f + i); glTexCoord2f(0.5f, 0.5f); glVertex2f(i == 1 ? 16 : 0, i == 2 ? 16 : 0); }
        glEnd();
        glReadPixels(0, 0, W, W, GL_RGBA, GL_UNSIGNED_BYTE, h ? b : a);
    }
    int same = !memcmp(a, b, sizeof a); same ? ok++ : bad++;
    printf("%-62s %s\n", "GL_FOG_HINT FASTEST vs NICEST images identical", same ? "ok" : "MISMATCH");
    /* 8. blit path: REPLACE of an RGBA8 texel and the 8-bit round trip c*(1/255f)*255 -> c */
    int rt = 1; for (int c = 0; c < 256; c++) if (te_unorm8(c * (1.0f / 255.0f)) != c) rt = 0;
    printf("%-62s %s\n", "lrintf((c*(1/255f))*255f) == c for all bytes", rt ? "ok" : "NO");
    printf("%d ok, %d mismatches\n", ok, bad);
    fflush(stdout); return 0;
}
