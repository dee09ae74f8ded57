/* Helpers for the texturing cases (tex_*): deterministic texel patterns, textured quads in window
 * and perspective space, error and query printing. Sampling rules: /work/probes/texture-sampling/FINDINGS.md;
 * texenv, fog, texgen: /work/probes/texenv-fog/FINDINGS.md. */
#ifndef FIXEDGL_TEX_H
#define FIXEDGL_TEX_H
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include "case.h"
#include <GL/glext.h>
#include <stdint.h>

/* Deterministic pseudo-random generator (xorshift32). */
static uint32_t tx_seed = 12345u;
static uint32_t tx_rand(void) {
    tx_seed ^= tx_seed << 13; tx_seed ^= tx_seed >> 17; tx_seed ^= tx_seed << 5;
    return tx_seed;
}

/* A w×h×d RGBA8 image of random texels (alpha random too); caller frees. */
static GLubyte *tx_random_rgba(int w, int h, int d, uint32_t seed) {
    tx_seed = seed ? seed : 1u;
    GLubyte *p = malloc((size_t)w * h * d * 4);
    for (int i = 0; i < w * h * d * 4; i++) p[i] = (GLubyte)(tx_rand() >> 11);
    return p;
}

/* A w×h RGBA8 checkerboard of `cell`-texel squares in colours a and b (each 4 bytes). */
static GLubyte *tx_checker(int w, int h, int cell, const GLubyte *a, const GLubyte *b) {
    GLubyte *p = malloc((size_t)w * h * 4);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) memcpy(p + (y * w + x) * 4, ((x / cell + y / cell) & 1) ? b : a, 4);
    return p;
}

/* A smooth w×h RGBA8 gradient with a little structure (good for LINEAR and mipmaps). */
static GLubyte *tx_gradient(int w, int h) {
    GLubyte *p = malloc((size_t)w * h * 4);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            GLubyte *q = p + (y * w + x) * 4;
            q[0] = (GLubyte)(x * 255 / (w > 1 ? w - 1 : 1));
            q[1] = (GLubyte)(y * 255 / (h > 1 ? h - 1 : 1));
            q[2] = (GLubyte)(((x ^ y) & 3) * 80);
            q[3] = (GLubyte)(255 - ((x + y) & 7) * 20);
        }
    return p;
}

/* Uploads a random RGBA8 2D texture of size w×h to the bound GL_TEXTURE_2D, level 0. */
static void tx_upload_random_2d(int w, int h, uint32_t seed) {
    GLubyte *p = tx_random_rgba(w, h, 1, seed);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
    free(p);
}

/* Uploads a full random mipmap chain for a w×h 2D texture, each level a different seed. */
static void tx_upload_random_mips(int w, int h, uint32_t seed) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int l = 0;; l++) {
        GLubyte *p = tx_random_rgba(w, h, 1, seed + 977u * l);
        glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
        free(p);
        if (w == 1 && h == 1) break;
        w = w > 1 ? w / 2 : 1;
        h = h > 1 ? h / 2 : 1;
    }
}

/* Uploads a mipmap chain where each level is one flat colour from a fixed palette (shows the level chosen). */
static const GLubyte tx_level_colours[10][4] = {
    {255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 0, 255}, {255, 0, 255, 255},
    {0, 255, 255, 255}, {255, 128, 0, 255}, {128, 0, 255, 255}, {255, 255, 255, 255}, {64, 64, 64, 255}};
static void tx_upload_level_colours(int w, int h) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int l = 0;; l++) {
        GLubyte *p = malloc((size_t)w * h * 4);
        for (int i = 0; i < w * h; i++) memcpy(p + i * 4, tx_level_colours[l % 10], 4);
        glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
        free(p);
        if (w == 1 && h == 1) break;
        w = w > 1 ? w / 2 : 1;
        h = h > 1 ? h / 2 : 1;
    }
}

static void tx_filter(GLenum min, GLenum mag) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)min);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint)mag);
}
static void tx_wrap(GLenum s, GLenum t) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)s);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (GLint)t);
}

/* A window-space quad (x0,y0)-(x1,y1) with texcoords (s0,t0)-(s1,t1). Needs case_window_ortho(). */
static void tx_quad(float x0, float y0, float x1, float y1, float s0, float t0, float s1, float t1) {
    glBegin(GL_QUADS);
    glTexCoord2f(s0, t0); glVertex2f(x0, y0);
    glTexCoord2f(s1, t0); glVertex2f(x1, y0);
    glTexCoord2f(s1, t1); glVertex2f(x1, y1);
    glTexCoord2f(s0, t1); glVertex2f(x0, y1);
    glEnd();
}

/* Perspective projection and a receding floor quad textured with (0,0)-(reps,reps): shows LOD changing. */
static void tx_persp_setup(void) {
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 40);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
}
static void tx_floor(float reps) {
    glBegin(GL_QUADS);
    glTexCoord2f(0.013f, 0.021f); glVertex3f(-1.93f, -0.97f, -1.05f);
    glTexCoord2f(reps + 0.013f, 0.021f); glVertex3f(1.91f, -0.97f, -1.05f);
    glTexCoord2f(reps + 0.013f, reps + 0.021f); glVertex3f(1.91f, -0.97f, -30.0f);
    glTexCoord2f(0.013f, reps + 0.021f); glVertex3f(-1.93f, -0.97f, -30.0f);
    glEnd();
}
/* A tilted quad (rotated about two axes) covering most of the view, texcoords scaled by `reps`. */
static void tx_tilted(float reps) {
    glPushMatrix();
    glTranslatef(0.05f, 0.03f, -2.6f);
    glRotatef(57.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(23.0f, 0.0f, 0.0f, 1.0f);
    glBegin(GL_QUADS);
    glTexCoord2f(-0.031f * reps, -0.017f * reps); glVertex3f(-1.3f, -1.3f, 0);
    glTexCoord2f(1.023f * reps, -0.017f * reps); glVertex3f(1.3f, -1.3f, 0);
    glTexCoord2f(1.023f * reps, 1.037f * reps); glVertex3f(1.3f, 1.3f, 0);
    glTexCoord2f(-0.031f * reps, 1.037f * reps); glVertex3f(-1.3f, 1.3f, 0);
    glEnd();
    glPopMatrix();
}


/* A window quad with smooth primary colours per corner (alpha too) and texcoords (0.013,0.021)-(1.013,1.021). */
static void tx_colour_quad(float x0, float y0, float x1, float y1) {
    glBegin(GL_QUADS);
    glColor4f(1.0f, 0.2f, 0.1f, 0.9f); glTexCoord2f(0.013f, 0.021f); glVertex2f(x0, y0);
    glColor4f(0.1f, 0.9f, 0.3f, 0.3f); glTexCoord2f(1.013f, 0.021f); glVertex2f(x1, y0);
    glColor4f(0.2f, 0.3f, 1.0f, 0.6f); glTexCoord2f(1.013f, 1.021f); glVertex2f(x1, y1);
    glColor4f(0.9f, 0.9f, 0.2f, 0.1f); glTexCoord2f(0.013f, 1.021f); glVertex2f(x0, y1);
    glEnd();
}
/* Binds a new 8×8 random texture stored as `ifmt` to GL_TEXTURE_2D of the active unit, LINEAR. */
static GLuint tx_new_random_tex(GLenum ifmt, uint32_t seed) {
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    GLubyte *p = tx_random_rgba(8, 8, 1, seed);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, (GLint)ifmt, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
    free(p);
    tx_filter(GL_LINEAR, GL_LINEAR);
    return t;
}

static void tx_err(const char *what) {
    GLenum e;
    int any = 0;
    while ((e = glGetError()) != GL_NO_ERROR) { printf("%s: error 0x%04x\n", what, e); any = 1; }
    if (!any) printf("%s: no error\n", what);
}
static void tx_print_texparam_i(const char *name, GLenum target, GLenum pname) {
    GLint v[4] = {-7, -7, -7, -7};
    glGetTexParameteriv(target, pname, v);
    printf("%s: %d\n", name, v[0]);
}
static void tx_print_level_i(const char *name, GLenum target, GLint level, GLenum pname) {
    GLint v = -7;
    glGetTexLevelParameteriv(target, level, pname, &v);
    printf("level %d %s: %d\n", level, name, v);
}
/* Prints width/height/depth/internal format/sizes of `level` of `target`. */
static void tx_print_level(GLenum target, GLint level) {
    static const struct { GLenum e; const char *n; } p[] = {
        {GL_TEXTURE_WIDTH, "width"}, {GL_TEXTURE_HEIGHT, "height"}, {GL_TEXTURE_DEPTH, "depth"},
        {GL_TEXTURE_BORDER, "border"}, {GL_TEXTURE_INTERNAL_FORMAT, "internal"},
        {GL_TEXTURE_RED_SIZE, "r"}, {GL_TEXTURE_GREEN_SIZE, "g"}, {GL_TEXTURE_BLUE_SIZE, "b"},
        {GL_TEXTURE_ALPHA_SIZE, "a"}, {GL_TEXTURE_LUMINANCE_SIZE, "l"}, {GL_TEXTURE_INTENSITY_SIZE, "i"},
        {GL_TEXTURE_DEPTH_SIZE, "d"}, {GL_TEXTURE_COMPRESSED, "compressed"}};
    printf("target 0x%x level %d:", target, level);
    for (unsigned i = 0; i < sizeof p / sizeof p[0]; i++) {
        GLint v = -7;
        glGetTexLevelParameteriv(target, level, p[i].e, &v);
        if (p[i].e == GL_TEXTURE_INTERNAL_FORMAT) printf(" %s=0x%x", p[i].n, v);
        else printf(" %s=%d", p[i].n, v);
    }
    printf("\n");
    GLenum e;
    while ((e = glGetError()) != GL_NO_ERROR) printf("  query error 0x%04x\n", e);
}
#endif
