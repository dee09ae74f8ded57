/* probe_lod.c - reads llvmpipe's LOD directly.  A 256x256 texture whose even levels are black and odd
 * levels white, GL_LINEAR_MIPMAP_LINEAR... no: GL_NEAREST_MIPMAP_LINEAR, MIRRORED_REPEAT (-> SoA float
 * path) into a GL_FLOAT OSMesa buffer: the red channel of a pixel is then exactly lod_fpart (or
 * 1 - lod_fpart on odd levels).  A screen-aligned quad maps s = x*rho/256 (t constant), so rho is
 * known exactly.  Also prints the level chosen with GL_NEAREST_MIPMAP_NEAREST (level colours = 16*l)
 * and the AoS weight (REPEAT, RGBA8 buffer) for comparison with the formulas in FINDINGS.md.
 * build: gcc -O1 -o probe_lod probe_lod.c -lOSMesa -lGL -lm
 * run:   LP_NUM_THREADS=0 ./probe_lod > probe_lod.out */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>

#define W 64
#define H 8
static float fast_log2(float x)
{
    unsigned b; memcpy(&b, &x, 4);
    float ip = (float)((int)((b >> 23) & 255) - 128);
    unsigned m = (b & 0x7fffff) | 0x3f800000; float fp; memcpy(&fp, &m, 4);
    return ip + fp;
}

static void make_tex(int mode)
{
    static unsigned char buf[256 * 256 * 4];
    for (int l = 0; l <= 8; l++) {
        int s = 256 >> l;
        unsigned char v = mode == 0 ? ((l & 1) ? 255 : 0) : (unsigned char)(16 * l);
        memset(buf, v, (size_t)s * s * 4);
        for (int i = 3; i < s * s * 4; i += 4) buf[i] = 255;
        glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA8, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    }
}

static void draw(float rho, float bias)
{
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, bias);
    glClear(GL_COLOR_BUFFER_BIT);
    /* window x in [0,W]: s = x * rho / 256 */
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0.3f); glVertex2f(-1, -1);
    glTexCoord2f(W * rho / 256.0f, 0.3f); glVertex2f(1, -1);
    glTexCoord2f(W * rho / 256.0f, 0.3f); glVertex2f(1, 1);
    glTexCoord2f(0, 0.3f); glVertex2f(-1, 1);
    glEnd();
    glFinish(); /* OSMesa copies to the user buffer only on glFinish/glFlush */
}

int main(void)
{
    OSMesaContext cf = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    float *fb = calloc(W * H * 4, 4);
    OSMesaMakeCurrent(cf, fb, GL_FLOAT, W, H);
    glViewport(0, 0, W, H);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    GLuint t[2];
    glGenTextures(2, t);
    glBindTexture(GL_TEXTURE_2D, t[0]);
    make_tex(0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT);
    glBindTexture(GL_TEXTURE_2D, t[1]);
    make_tex(1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT);

    printf("# rho = texels per pixel (ds/dx*256, dt=0). lod_model = 0.5*fast_log2(rho^2) (+bias)\n");
    printf("# %-10s %-10s %-10s | %-12s %-12s | NEAREST_MIPMAP_NEAREST level: bias0 bias1e-3\n",
           "rho", "log2(rho)", "lod_model", "fpart_lp", "fpart_model");
    int bad = 0, n = 0;
    for (int k = 0; k <= 120; k++) {
        /* dyadic rho so that the interpolated texcoords and their differences are exact */
        float rho = k <= 88 ? 0.5f + k / 32.0f : 4.0f + (k - 88) / 4.0f;
        glBindTexture(GL_TEXTURE_2D, t[0]);
        draw(rho, 0.0f);
        float r = fb[(H / 2 * W + W / 2) * 4];
        float r2 = rho * rho;
        float lod = fast_log2(r2) * 0.5f;
        float fp = lod - floorf(lod);
        int il = (int)floorf(lod);
        float fpart_lp = (lod <= 0 || il >= 8) ? -1 : ((il & 1) ? 1.0f - r : r);
        /* nearest level */
        glBindTexture(GL_TEXTURE_2D, t[1]);
        draw(rho, 0.0f);
        int lv0 = (int)lrintf(fb[(H / 2 * W + W / 2) * 4] * 255.0f) / 16;
        draw(rho, 0.001f);
        int lv1 = (int)lrintf(fb[(H / 2 * W + W / 2) * 4] * 255.0f) / 16;
        int ok = fpart_lp < 0 || fabsf(fpart_lp - fp) < 1e-6f;
        n++; bad += !ok;
        printf("%-12.7g %-10.6f %-10.6f | %-12.8g %-12.8g | %d %d %s\n", rho, log2f(rho), lod, fpart_lp, fp, lv0, lv1,
               ok ? "" : "MISMATCH");
    }
    printf("# %d/%d fpart values match the model\n", n - bad, n);

    /* Level choice for GL_NEAREST_MIPMAP_NEAREST at rho^2 = 2^(2j+1) exactly (lod = j + 0.5):
     * s = (x+y)*a, t = (y-x)*a with a*256 = 2^j.  No bias/clamp -> lp_build_ilog2_sqrt: (e+1)>>1 = j+1;
     * MIN_LOD = 1e-4 (general path, lod not changed): iround(j+0.5) = round-half-even;
     * bias -1/256 -> j. */
    printf("\n# NEAREST_MIPMAP_NEAREST at lod = j+0.5 exactly: j | no bias | MIN_LOD 1e-4 | bias -1/256 | bias +1/256\n");
    glBindTexture(GL_TEXTURE_2D, t[1]);
    for (int j = 0; j <= 5; j++) {
        int lv[4];
        for (int v = 0; v < 4; v++) {
            float a = ldexpf(1.0f, j) / 256.0f;
            glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, v == 1 ? 1e-4f : -1000.0f);
            glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, v == 2 ? -1.0f / 256 : v == 3 ? 1.0f / 256 : 0.0f);
            glClear(GL_COLOR_BUFFER_BIT);
            glBegin(GL_QUADS);  /* window x,y in [0,W]x[0,H] */
            glTexCoord2f(0, 0); glVertex2f(-1, -1);
            glTexCoord2f(W * a, -W * a); glVertex2f(1, -1);
            glTexCoord2f((W + H) * a, (H - W) * a); glVertex2f(1, 1);
            glTexCoord2f(H * a, H * a); glVertex2f(-1, 1);
            glEnd();
            glFinish();
            lv[v] = (int)lrintf(fb[(H / 2 * W + W / 2) * 4] * 255.0f) / 16;
        }
        printf("%d | %d | %d | %d | %d\n", j, lv[0], lv[1], lv[2], lv[3]);
    }
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -1000.0f);
    return 0;
}
