/* probe_complete.c - texture completeness on llvmpipe: for each scenario (images present per level,
 * BASE_LEVEL/MAX_LEVEL) and minification filter, whether the texture is used (GL_REPLACE gives the texel
 * colour) or the unit is disabled (the primary colour shows). crates/raster's completeness test replays
 * the same scenarios.
 * Lines: "<scenario> <min filter> used|disabled"
 * build: cc -O1 -o probe_complete probe_complete.c -lOSMesa -lGL
 * run:   LP_NUM_THREADS=0 ./probe_complete > probe_complete.out */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static unsigned char texel[64 * 64 * 4];
static void img(GLenum target, int level, GLenum ifmt, int w, int h, int d)
{
    if (target == GL_TEXTURE_1D) glTexImage1D(target, level, ifmt, w, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    else if (target == GL_TEXTURE_3D) glTexImage3D(target, level, ifmt, w, h, d, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    else glTexImage2D(target, level, ifmt, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
}
static void cube(int level, GLenum ifmt, int w, int skip_face, int odd_face, int odd_w, GLenum odd_fmt)
{
    for (int f = 0; f < 6; f++) {
        if (f == skip_face) continue;
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, level, f == odd_face ? odd_fmt : ifmt, f == odd_face ? odd_w : w,
                     f == odd_face ? odd_w : w, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    }
}

static GLuint tex;
static GLenum cur;
static void begin(GLenum target)
{
    glDeleteTextures(1, &tex);
    glGenTextures(1, &tex);
    glBindTexture(target, tex);
    cur = target;
}

static void report(const char *name)
{
    static const GLenum mins[6] = { GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                                    GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR };
    static const char *mn[6] = { "NEAREST", "LINEAR", "NEAREST_MIPMAP_NEAREST", "LINEAR_MIPMAP_NEAREST",
                                 "NEAREST_MIPMAP_LINEAR", "LINEAR_MIPMAP_LINEAR" };
    for (int m = 0; m < 6; m++) {
        glTexParameteri(cur, GL_TEXTURE_MIN_FILTER, mins[m]);
        glEnable(cur);
        glColor4f(0, 0, 1, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_QUADS);
        glTexCoord3f(0.5f, 0.5f, 1); glVertex2f(-1, -1);
        glTexCoord3f(0.5f, 0.5f, 1); glVertex2f(1, -1);
        glTexCoord3f(0.5f, 0.5f, 1); glVertex2f(1, 1);
        glTexCoord3f(0.5f, 0.5f, 1); glVertex2f(-1, 1);
        glEnd();
        unsigned char px[4];
        glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        glDisable(cur);
        printf("%s %s %s\n", name, mn[m], px[0] == 255 ? "used" : px[2] == 255 ? "disabled" : "?");
    }
}

int main(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    void *b = calloc(4 * 4, 4);
    OSMesaMakeCurrent(c, b, GL_UNSIGNED_BYTE, 4, 4);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    for (int i = 0; i < 64 * 64; i++) { texel[i * 4] = 255; texel[i * 4 + 1] = 0; texel[i * 4 + 2] = 0; texel[i * 4 + 3] = 255; }

    begin(GL_TEXTURE_2D); img(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 1); report("2d-level0-only");
    begin(GL_TEXTURE_2D); for (int l = 0; l < 3; l++) img(GL_TEXTURE_2D, l, GL_RGBA8, 4 >> l, 4 >> l, 1); report("2d-full-chain");
    begin(GL_TEXTURE_2D); img(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 1); img(GL_TEXTURE_2D, 1, GL_RGBA8, 3, 3, 1); img(GL_TEXTURE_2D, 2, GL_RGBA8, 1, 1, 1); report("2d-level1-wrong-size");
    begin(GL_TEXTURE_2D); img(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 1); img(GL_TEXTURE_2D, 1, GL_RGBA, 2, 2, 1); img(GL_TEXTURE_2D, 2, GL_RGBA8, 1, 1, 1); report("2d-level1-other-internal-format");
    begin(GL_TEXTURE_2D); img(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 1); img(GL_TEXTURE_2D, 2, GL_RGBA8, 1, 1, 1); report("2d-level1-missing");
    begin(GL_TEXTURE_2D); img(GL_TEXTURE_2D, 1, GL_RGBA8, 2, 2, 1); img(GL_TEXTURE_2D, 2, GL_RGBA8, 1, 1, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1); report("2d-base1-no-level0");
    begin(GL_TEXTURE_2D); img(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 1); img(GL_TEXTURE_2D, 1, GL_RGBA8, 2, 2, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1); report("2d-max1-two-levels");
    begin(GL_TEXTURE_2D); for (int l = 0; l < 3; l++) img(GL_TEXTURE_2D, l, GL_RGBA8, 4 >> l, 4 >> l, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 2); glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1); report("2d-base2-max1");
    begin(GL_TEXTURE_2D); img(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 1); glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1); report("2d-base1-missing");
    begin(GL_TEXTURE_2D); img(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 1); report("2d-1x1");
    begin(GL_TEXTURE_2D); img(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 2, 1); img(GL_TEXTURE_2D, 1, GL_RGBA8, 2, 1, 1); img(GL_TEXTURE_2D, 2, GL_RGBA8, 1, 1, 1); report("2d-4x2-chain");
    begin(GL_TEXTURE_2D); img(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 2, 1); img(GL_TEXTURE_2D, 1, GL_RGBA8, 2, 1, 1); report("2d-4x2-missing-1x1");
    begin(GL_TEXTURE_1D); img(GL_TEXTURE_1D, 0, GL_RGBA8, 4, 1, 1); img(GL_TEXTURE_1D, 1, GL_RGBA8, 2, 1, 1); img(GL_TEXTURE_1D, 2, GL_RGBA8, 1, 1, 1); report("1d-full-chain");
    begin(GL_TEXTURE_3D); img(GL_TEXTURE_3D, 0, GL_RGBA8, 4, 2, 2); img(GL_TEXTURE_3D, 1, GL_RGBA8, 2, 1, 1); img(GL_TEXTURE_3D, 2, GL_RGBA8, 1, 1, 1); report("3d-full-chain");
    begin(GL_TEXTURE_3D); img(GL_TEXTURE_3D, 0, GL_RGBA8, 4, 2, 2); img(GL_TEXTURE_3D, 1, GL_RGBA8, 2, 1, 2); img(GL_TEXTURE_3D, 2, GL_RGBA8, 1, 1, 1); report("3d-level1-wrong-depth");
    begin(GL_TEXTURE_CUBE_MAP); cube(0, GL_RGBA8, 4, -1, -1, 0, 0); report("cube-level0-only");
    begin(GL_TEXTURE_CUBE_MAP); cube(0, GL_RGBA8, 4, 3, -1, 0, 0); report("cube-face3-missing");
    begin(GL_TEXTURE_CUBE_MAP); cube(0, GL_RGBA8, 4, -1, 2, 2, GL_RGBA8); report("cube-face2-other-size");
    begin(GL_TEXTURE_CUBE_MAP); cube(0, GL_RGBA8, 4, -1, 5, 4, GL_RGBA); report("cube-face5-other-internal-format");
    begin(GL_TEXTURE_CUBE_MAP); for (int l = 0; l < 3; l++) cube(l, GL_RGBA8, 4 >> l, -1, -1, 0, 0); report("cube-full-chain");
    begin(GL_TEXTURE_CUBE_MAP); for (int l = 0; l < 3; l++) cube(l, GL_RGBA8, 4 >> l, l == 1 ? 4 : -1, -1, 0, 0); report("cube-level1-face4-missing");
    return 0;
}
