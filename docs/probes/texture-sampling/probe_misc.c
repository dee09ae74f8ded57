/* probe_misc.c - texture borders (border = 1 images), depth-texture float upload conversion,
 * incomplete textures in the fixed-function pipeline, LOD-bias limits.
 * build: gcc -O1 -o probe_misc probe_misc.c -lOSMesa -lGL -lm
 * run:   LP_NUM_THREADS=0 ./probe_misc > probe_misc.out */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>

#define W 16
#define H 16
static unsigned char fb[W * H * 4];

static void quad(float s0, float t0, float s1, float t1)
{
    glBegin(GL_QUADS);
    glTexCoord2f(s0, t0); glVertex2f(-1, -1);
    glTexCoord2f(s1, t0); glVertex2f(1, -1);
    glTexCoord2f(s1, t1); glVertex2f(1, 1);
    glTexCoord2f(s0, t1); glVertex2f(-1, 1);
    glEnd();
}

int main(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    void *b = calloc(W * H, 4);
    OSMesaMakeCurrent(c, b, GL_UNSIGNED_BYTE, W, H);
    glViewport(0, 0, W, H);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

    /* 1. border = 1: a 6x6 image (4x4 interior + border ring) */
    {
        unsigned char img[6 * 6 * 4];
        for (int y = 0; y < 6; y++)
            for (int x = 0; x < 6; x++) {
                unsigned char *p = &img[(y * 6 + x) * 4];
                int border = x == 0 || y == 0 || x == 5 || y == 5;
                p[0] = (unsigned char)(border ? 255 : x * 40); p[1] = (unsigned char)(border ? 0 : y * 40);
                p[2] = border ? 255 : 0; p[3] = 255;
            }
        while (glGetError()) ;
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 6, 6, 1, GL_RGBA, GL_UNSIGNED_BYTE, img);
        printf("border=1 6x6 image: glGetError 0x%x\n", glGetError());
        GLint w, h, bd;
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &h);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_BORDER, &bd);
        printf("  GL_TEXTURE_WIDTH %d HEIGHT %d BORDER %d\n", w, h, bd);
        unsigned char back[6 * 6 * 4];
        memset(back, 0xee, sizeof back);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
        printf("  glGetTexImage row 0:");
        for (int x = 0; x < 6; x++) printf(" (%d,%d,%d)", back[x * 4], back[x * 4 + 1], back[x * 4 + 2]);
        printf("\n");
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP);
        float bc[4] = { 0, 1, 0, 1 };
        glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bc);
        glEnable(GL_TEXTURE_2D);
        glClear(GL_COLOR_BUFFER_BIT);
        quad(-0.25f, -0.25f, 1.25f, 1.25f);   /* 16 px over 1.5 texture widths */
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, fb);
        printf("  GL_CLAMP + LINEAR, bottom row (s from -0.25 to 1.25):");
        for (int x = 0; x < W; x++) printf(" (%d,%d,%d)", fb[x * 4], fb[x * 4 + 1], fb[x * 4 + 2]);
        printf("\n  -> the border texels are dropped (strip_texture_border); the border COLOUR is blended\n");
    }

    /* 2. depth textures: float upload -> stored integer (read back as GL_UNSIGNED_INT) */
    {
        static const GLenum f[3] = { GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32 };
        static const int bits[3] = { 16, 24, 32 };
        float d[64];
        for (int i = 0; i < 64; i++) d[i] = i < 32 ? (float)i / 31.0f : (float)((i * 2654435761u) % 1000003u) / 1000003.0f;
        d[0] = 0.0f; d[1] = 1.0f; d[2] = 0.5f; d[3] = 1.0f / 65535.0f * 0.5f; d[4] = 0.99999994f; d[5] = 1.0f / 16777215.0f * 1.5f;
        d[6] = -0.25f; d[7] = 1.5f;
        for (int k = 0; k < 3; k++) {
            GLuint u[64];
            glTexImage2D(GL_TEXTURE_2D, 0, f[k], 64, 1, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d);
            glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, u);
            int n = bits[k], ok_round = 0, ok_trunc = 0, ok_rd = 0;
            double mx = (double)((1ull << n) - 1);
            for (int i = 0; i < 64; i++) {
                double x = d[i] < 0 ? 0 : d[i] > 1 ? 1 : d[i];
                unsigned long long st = n == 32 ? u[i] : (u[i] >> (32 - n));
                ok_round += st == (unsigned long long)llrint(x * mx);
                ok_trunc += st == (unsigned long long)(x * mx);
                ok_rd += st == (unsigned long long)llrintf((float)x * (float)mx);
            }
            printf("depth %d-bit from GL_FLOAT: %d/64 = rint(d*(2^n-1)) (double), %d/64 = trunc, %d/64 = rintf in float;"
                   "  d=0.5 -> 0x%08x, d=1 -> 0x%08x, d=0.99999994 -> 0x%08x\n", n, ok_round, ok_trunc, ok_rd, u[2], u[1], u[4]);
        }
    }

    /* 3. incomplete texture (mipmap filter, only level 0) */
    {
        unsigned char img[4 * 4 * 4];
        memset(img, 200, sizeof img);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
        glColor4f(0.2f, 0.4f, 0.6f, 0.8f);
        glClear(GL_COLOR_BUFFER_BIT);
        quad(0, 0, 1, 1);
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, fb);
        printf("incomplete texture + GL_REPLACE, primary (51,102,153,204): pixel = (%d,%d,%d,%d)\n", fb[0], fb[1], fb[2], fb[3]);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glClear(GL_COLOR_BUFFER_BIT);
        quad(0, 0, 1, 1);
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, fb);
        printf("incomplete texture + GL_MODULATE: pixel = (%d,%d,%d,%d)\n", fb[0], fb[1], fb[2], fb[3]);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    }

    /* 4. LOD bias limits and queries */
    {
        GLfloat mb;
        glGetFloatv(GL_MAX_TEXTURE_LOD_BIAS, &mb);
        glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 100.0f);
        GLfloat ub; glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, &ub);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 0.30001f);
        GLfloat ob; glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, &ob);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -5.5f);
        GLfloat ml; glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, &ml);
        printf("GL_MAX_TEXTURE_LOD_BIAS %g; unit bias set 100 reads %g; object bias set 0.30001 reads %.9g; MIN_LOD -5.5 reads %g\n",
               mb, ub, ob, ml);
        printf("glGetError 0x%x\n", glGetError());
    }
    return 0;
}
