/* run: gcc -O1 -ffp-contract=off -o p_values p_values.c -lOSMesa -lGL -lm && MESA_SHADER_CACHE_DISABLE=true LP_NUM_THREADS=0 ./p_values > p_values.out
 * Exact fragment colours of a few texture-environment / colour-sum / fog states on llvmpipe, read from an RGBA32F
 * colour buffer as float bit patterns (and from RGBA8), for unit tests of fixedgl's texenv program
 * (crates/raster/src/fragment/texenv.rs). One flat-shaded quad over the 4x4 buffer per case; per-vertex primary and
 * secondary colour and fog coordinate (GL_FOG_COORD source) inside glBegin; each unit has a 1x1 texture with the
 * bytes given, uploaded from GL_RGBA data with the internal format named (texel = byte * (1/255f), p_texel.out). */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

typedef struct { GLenum fmt; unsigned char t[4]; GLenum mode; GLenum crgb, ca; GLenum srgb[3], sa[3], orgb[3], oa[3];
                 float rs, as; float env[4]; } unit_t;
static GLuint tex[8];

static void setup_unit(int u, const unit_t *p) {
    glActiveTexture(GL_TEXTURE0 + u);
    glBindTexture(GL_TEXTURE_2D, tex[u]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, p->fmt, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, p->t);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, p->mode);
    if (p->mode == GL_COMBINE) {
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, p->crgb);
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, p->ca);
        for (int i = 0; i < 3; i++) {
            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB + i, p->srgb[i]); glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA + i, p->sa[i]);
            glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB + i, p->orgb[i]); glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA + i, p->oa[i]);
        }
        glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, p->rs); glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, p->as);
    }
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, p->env);
}

static void run(const char *name, int nu, const unit_t *units, int colorsum, GLenum fog, float fs, float fe, float fd,
                const float fcol[4], const float prim[4], const float sec[3], float fogc) {
    for (int u = 0; u < 8; u++) { glActiveTexture(GL_TEXTURE0 + u); glDisable(GL_TEXTURE_2D); }
    for (int u = 0; u < nu; u++) setup_unit(u, &units[u]);
    if (colorsum) glEnable(GL_COLOR_SUM); else glDisable(GL_COLOR_SUM);
    if (fog) { glEnable(GL_FOG); glFogi(GL_FOG_MODE, fog); glFogf(GL_FOG_START, fs); glFogf(GL_FOG_END, fe);
               glFogf(GL_FOG_DENSITY, fd); glFogfv(GL_FOG_COLOR, fcol); } else glDisable(GL_FOG);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (int v = 0; v < 4; v++) {
        glColor4fv(prim); glSecondaryColor3fv(sec); glFogCoordf(fogc);
        for (int u = 0; u < nu; u++) glMultiTexCoord2f(GL_TEXTURE0 + u, 0.5f, 0.5f);
        glVertex2f(v == 1 || v == 2 ? 1 : -1, v >= 2 ? 1 : -1);
    }
    glEnd(); glFinish();
    check_err(name);
    float *p = pxf(1, 1), rp[4];
    unsigned b[4]; memcpy(b, p, 16);
    printf("%-44s float %.9g %.9g %.9g %.9g  bits %08x %08x %08x %08x\n", name, p[0], p[1], p[2], p[3], b[0], b[1], b[2], b[3]);
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_FLOAT, rp);
    if (memcmp(rp, p, 16)) printf("%-44s glReadPixels(GL_FLOAT) differs: %.9g %.9g %.9g %.9g\n", "", rp[0], rp[1], rp[2], rp[3]);
}

#define T GL_TEXTURE
#define P GL_PREVIOUS
#define K GL_CONSTANT
#define PC GL_PRIMARY_COLOR
#define C GL_SRC_COLOR
#define IC GL_ONE_MINUS_SRC_COLOR
#define A GL_SRC_ALPHA
#define IA GL_ONE_MINUS_SRC_ALPHA
int main(void) {
    ctx_open(4, 4, GL_FLOAT);
    printf("renderer %s; RGBA32F buffer; prim/sec/fogc per case below\n", drv_name());
    glGenTextures(8, tex);
    glShadeModel(GL_FLAT);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    const float prim[4] = {0.3f, 0.55f, 0.8f, 0.65f}, sec[3] = {0.2f, 0.05f, 0.35f}, fcol[4] = {0.7f, 0.4f, 0.1f, 1};
    const float z4[4] = {0, 0, 0, 0}, prim2[4] = {0.9f, 0.6f, 0.5f, 0.65f};
    printf("inputs: primary 0.3 0.55 0.8 0.65, secondary 0.2 0.05 0.35, fog coordinate 2.5, fog colour 0.7 0.4 0.1; prim2 0.9 0.6 0.5 0.65\n");
    unit_t u1[1] = {{GL_RGBA, {200, 100, 40, 180}, GL_COMBINE, GL_ADD_SIGNED, GL_SUBTRACT, {PC, T, K}, {T, PC, K}, {IC, C, A}, {A, A, A}, 1, 1, {0}}};
    run("1 ADD_SIGNED(1-prim, tex) / SUBTRACT(tex, prim)", 1, u1, 0, 0, 0, 1, 1, fcol, prim, sec, 2.5f);
    unit_t u2[1] = {{GL_RGBA, {200, 100, 40, 180}, GL_COMBINE, GL_INTERPOLATE, GL_INTERPOLATE, {T, K, PC}, {T, K, PC}, {C, C, A}, {A, A, A}, 2, 1, {0.25f, 0.6f, 1.5f, 0.9f}}};
    run("2 INTERPOLATE(tex, const, prim.a) x2 + sum", 1, u2, 1, 0, 0, 1, 1, fcol, prim, sec, 2.5f);
    unit_t u3[1] = {{GL_RGBA, {160, 128, 128, 60}, GL_COMBINE, GL_DOT3_RGBA, GL_REPLACE, {T, PC, K}, {T, PC, K}, {C, C, A}, {A, A, A}, 1, 4, {0}}};
    run("3 DOT3_RGBA(tex, prim2) alpha scale 4", 1, u3, 0, 0, 0, 1, 1, fcol, prim2, sec, 2.5f);
    unit_t u4[1] = {{GL_RGBA, {160, 128, 128, 60}, GL_COMBINE, GL_DOT3_RGBA_EXT, GL_REPLACE, {T, PC, K}, {T, PC, K}, {C, C, A}, {A, A, A}, 4, 4, {0}}};
    run("4 DOT3_RGBA_EXT(tex, prim2) scales 4/4", 1, u4, 0, 0, 0, 1, 1, fcol, prim2, sec, 2.5f);
    unit_t u5[1] = {{GL_RGBA, {160, 128, 128, 60}, GL_COMBINE, GL_DOT3_RGB_EXT, GL_MODULATE, {T, PC, K}, {T, PC, K}, {C, C, A}, {A, A, A}, 4, 2, {0}}};
    run("5 DOT3_RGB_EXT scale 4 / MODULATE x2, prim2", 1, u5, 0, 0, 0, 1, 1, fcol, prim2, sec, 2.5f);
    unit_t u5b[1] = {{GL_RGBA, {160, 128, 128, 60}, GL_COMBINE, GL_DOT3_RGB, GL_MODULATE, {T, PC, K}, {T, PC, K}, {C, C, A}, {A, A, A}, 4, 2, {0}}};
    run("5b DOT3_RGB (ARB) scale 4 / MODULATE x2, prim2", 1, u5b, 0, 0, 0, 1, 1, fcol, prim2, sec, 2.5f);
    unit_t u6[2] = {{GL_RGBA, {200, 100, 40, 180}, GL_DECAL, 0, 0, {0}, {0}, {0}, {0}, 1, 1, {0}},
                    {GL_LUMINANCE, {90, 0, 0, 0}, GL_BLEND, 0, 0, {0}, {0}, {0}, {0}, 1, 1, {0.1f, 0.9f, 0.5f, 0.3f}}};
    run("6 DECAL RGBA, BLEND LUMINANCE + sum + LINEAR", 2, u6, 1, GL_LINEAR, -1, 6, 1, fcol, prim, sec, 2.5f);
    unit_t u7[1] = {{GL_RGB, {200, 100, 40, 180}, GL_MODULATE, 0, 0, {0}, {0}, {0}, {0}, 1, 1, {0}}};
    run("7 MODULATE RGB + EXP2 density 0.37", 1, u7, 0, GL_EXP2, 0, 1, 0.37f, fcol, prim, sec, 2.5f);
    run("8 MODULATE RGB + EXP density 0.37 + sum", 1, u7, 1, GL_EXP, 0, 1, 0.37f, fcol, prim, sec, 2.5f);
    unit_t u9[2] = {{GL_RGBA, {200, 100, 40, 180}, GL_COMBINE, GL_REPLACE, GL_REPLACE, {T, P, K}, {T, P, K}, {IC, C, A}, {IA, A, A}, 1, 1, {0}},
                    {GL_RGBA, {10, 20, 30, 40}, GL_COMBINE, GL_MODULATE, GL_ADD, {P, PC, K}, {P, PC, K}, {IC, C, A}, {IA, A, A}, 1, 1, {0}}};
    run("9 REPLACE(1-tex0); MODULATE(1-prev, prim)", 2, u9, 0, 0, 0, 1, 1, fcol, prim, sec, 2.5f);
    unit_t u10[3] = {{GL_INTENSITY, {77, 0, 0, 0}, GL_ADD, 0, 0, {0}, {0}, {0}, {0}, 1, 1, {0}},
                     {GL_ALPHA, {0, 0, 0, 99}, GL_BLEND, 0, 0, {0}, {0}, {0}, {0}, 1, 1, {0.5f, 0.5f, 0.5f, 0.5f}},
                     {GL_RGBA, {30, 60, 90, 120}, GL_COMBINE, GL_INTERPOLATE, GL_ADD_SIGNED, {GL_TEXTURE0, P, GL_TEXTURE2}, {GL_TEXTURE1, P, K}, {C, IC, IA}, {A, IA, A}, 1, 2, {0.2f, 0.4f, 0.6f, 0.8f}}};
    run("10 ADD I; BLEND A; INTERPOLATE(tex0, 1-prev, 1-tex2.a)", 3, u10, 1, GL_LINEAR, 0, 4, 1, fcol, prim, sec, 2.5f);
    unit_t u11[1] = {{GL_RGBA, {200, 100, 40, 180}, GL_COMBINE, GL_REPLACE, GL_REPLACE, {K, P, K}, {K, P, K}, {C, C, A}, {A, A, A}, 1, 1, {1.5f, -0.5f, 0.25f, 2.0f}}};
    run("11 REPLACE(const (1.5, -0.5, 0.25, 2))", 1, u11, 0, 0, 0, 1, 1, fcol, prim, sec, 2.5f);
    const float bigc[4] = {1.5f, -0.25f, 0.5f, 1};
    run("12 REPLACE(const) + LINEAR fog colour (1.5, -0.25, 0.5)", 1, u11, 0, GL_LINEAR, 0, 5, 1, bigc, prim, sec, 2.5f);
    const float bigp[4] = {1.25f, -0.5f, 0.5f, 1.5f}, bigs[3] = {0.5f, 0.5f, -0.75f};
    unit_t u13[1] = {{GL_RGBA, {200, 100, 40, 180}, GL_MODULATE, 0, 0, {0}, {0}, {0}, {0}, 1, 1, {0}}};
    run("13 MODULATE, prim (1.25,-0.5,0.5,1.5) sec (.5,.5,-.75) + sum", 1, u13, 1, 0, 0, 1, 1, fcol, bigp, bigs, 2.5f);
    (void)z4;
    fflush(stdout);
    return 0;
}
