/* run: gcc -O1 -ffp-contract=off -o p_transfer p_transfer.c -lOSMesa -lGLU -lGL -lm && LP_NUM_THREADS=0 ./p_transfer > p_transfer.out
 * Pixel transfer: glPixelMap / glGetPixelMap, glPixelTransfer state and errors, and the arithmetic of
 * scale/bias and colour maps on DrawPixels, CopyPixels, ReadPixels, TexImage; COLOR_INDEX draws. */
#include "pp.h"
#define W 64
#define H 64
static float frand(float a, float b) { return a + (b - a) * (float)rand() / (float)RAND_MAX; }
static int rne8(float v) { if (!(v > 0)) v = 0; if (v > 1) v = 1; return (int)lrintf(v * 255.0f); }
static float cl01(float v) { return v < 0 ? 0 : v > 1 ? 1 : v; }
static float sc[4], bi[4];
static int msize[4]; static float mapv[4][256];
static void set_transfer(int sb, int maps) {
    GLenum S[4] = {GL_RED_SCALE, GL_GREEN_SCALE, GL_BLUE_SCALE, GL_ALPHA_SCALE}, B[4] = {GL_RED_BIAS, GL_GREEN_BIAS, GL_BLUE_BIAS, GL_ALPHA_BIAS};
    GLenum M[4] = {GL_PIXEL_MAP_R_TO_R, GL_PIXEL_MAP_G_TO_G, GL_PIXEL_MAP_B_TO_B, GL_PIXEL_MAP_A_TO_A};
    for (int c = 0; c < 4; c++) {
        sc[c] = sb ? frand(-0.5f, 2) : 1; bi[c] = sb ? frand(-0.5f, 0.5f) : 0;
        glPixelTransferf(S[c], sc[c]); glPixelTransferf(B[c], bi[c]);
        if (maps) { msize[c] = 1 + rand() % 256; if (rand() % 3 == 0) msize[c] = 1 << (rand() % 9); for (int i = 0; i < msize[c]; i++) mapv[c][i] = frand(0, 1); glPixelMapfv(M[c], msize[c], mapv[c]); }
    }
    glPixelTransferi(GL_MAP_COLOR, maps);
}
static void reset_transfer(void) {
    GLenum S[4] = {GL_RED_SCALE, GL_GREEN_SCALE, GL_BLUE_SCALE, GL_ALPHA_SCALE}, B[4] = {GL_RED_BIAS, GL_GREEN_BIAS, GL_BLUE_BIAS, GL_ALPHA_BIAS};
    for (int c = 0; c < 4; c++) { glPixelTransferf(S[c], 1); glPixelTransferf(B[c], 0); }
    glPixelTransferi(GL_MAP_COLOR, 0);
}
/* GPU path (DrawPixels/CopyPixels): fma scale/bias, then 256x256 RGBA8 map texture (nearest) */
static int gpu_model(int c, unsigned char v, int sb, int maps, int fused) {
    float f = (float)v * (1.0f / 255.0f);
    if (sb) f = fused ? fmaf(f, sc[c], bi[c]) : f * sc[c] + bi[c];
    if (maps) {
        int j = (int)floorf(f * 256.0f); if (j < 0) j = 0; if (j > 255) j = 255;
        float m = mapv[c][j * msize[c] / 256];
        return rne8(m);
    }
    return rne8(f);
}
/* CPU path (ReadPixels/TexImage): c*scale+bias (unfused), map index lroundeven(clamp(c)*(size-1)), clamp */
static float cpu_model(int c, unsigned char v, int sb, int maps) {
    float f = (float)v * (1.0f / 255.0f);
    if (sb) f = f * sc[c] + bi[c];
    if (maps) { float r = cl01(f); f = mapv[c][(int)rintf(r * (float)(msize[c] - 1))]; }
    return cl01(f);
}
int main(void) {
    ctx_open(W, H);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1); glPixelStorei(GL_PACK_ALIGNMENT, 1);
    /* ---------- 1. pixel map state ---------- */
    {
        GLint s; glGetIntegerv(GL_PIXEL_MAP_R_TO_R_SIZE, &s); GLint mx; glGetIntegerv(GL_MAX_PIXEL_MAP_TABLE, &mx);
        GLfloat f[4]; glGetPixelMapfv(GL_PIXEL_MAP_I_TO_R, f); GLint si; glGetIntegerv(GL_PIXEL_MAP_S_TO_S_SIZE, &si);
        printf("defaults: R_TO_R size %d, MAX_PIXEL_MAP_TABLE %d, I_TO_R[0] = %g, S_TO_S size %d\n", s, mx, f[0], si);
        GLfloat v3[3] = {0.5f, 1.5f, -0.25f};
        err(); glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, v3); printf("PixelMapfv(R_TO_R, 3): %s\n", en(err()));
        glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, f); printf("  stored %g %g %g (clamped)\n", f[0], f[1], f[2]);
        glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, v3); printf("PixelMapfv(I_TO_R, 3): %s\n", en(err()));
        glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 3, v3); printf("PixelMapfv(I_TO_I, 3) (non power of two): %s\n", en(err()));
        glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 3, v3); printf("PixelMapfv(S_TO_S, 3): %s\n", en(err()));
        glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, v3); printf("PixelMapfv(R_TO_R, 0): %s\n", en(err()));
        static GLfloat big[300]; glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 257, big); printf("PixelMapfv(R_TO_R, 257): %s\n", en(err()));
        glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 256, big); printf("PixelMapfv(R_TO_R, 256): %s\n", en(err()));
        glPixelMapfv(0x1234, 2, v3); printf("PixelMapfv(bogus, 2): %s ; ", en(err())); glPixelMapfv(0x1234, 0, v3); printf("(bogus, 0): %s ; ", en(err()));
        glPixelMapfv(0x1234, 3, v3); printf("(bogus, 3): %s\n", en(err()));
        GLfloat ii[2] = {3.7f, -2.5f}; glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 2, ii); glGetPixelMapfv(GL_PIXEL_MAP_I_TO_I, f); printf("I_TO_I fv {3.7,-2.5} -> %g %g\n", f[0], f[1]);
        GLfloat ss[4] = {3.7f, -2.5f, 2.5f, 300.2f}; glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 4, ss); glGetPixelMapfv(GL_PIXEL_MAP_S_TO_S, f);
        GLuint u[4]; GLushort us[4]; glGetPixelMapuiv(GL_PIXEL_MAP_S_TO_S, u); glGetPixelMapusv(GL_PIXEL_MAP_S_TO_S, us);
        printf("S_TO_S fv {3.7,-2.5,2.5,300.2} -> fv %g %g %g %g ; uiv %08x %08x %08x %08x ; usv %u %u %u %u\n", f[0], f[1], f[2], f[3], u[0], u[1], u[2], u[3], us[0], us[1], us[2], us[3]);
        GLuint ui[4] = {0, 0x80000000u, 0xffffffffu, 12345}; glPixelMapuiv(GL_PIXEL_MAP_G_TO_G, 4, ui); glGetPixelMapfv(GL_PIXEL_MAP_G_TO_G, f);
        glGetPixelMapuiv(GL_PIXEL_MAP_G_TO_G, u); glGetPixelMapusv(GL_PIXEL_MAP_G_TO_G, us);
        printf("G_TO_G uiv {0,0x80000000,0xffffffff,12345} -> fv %.9g %.9g %.9g %.9g ; uiv %u %u %u %u ; usv %u %u %u %u\n", f[0], f[1], f[2], f[3], u[0], u[1], u[2], u[3], us[0], us[1], us[2], us[3]);
        GLushort usi[4] = {0, 32768, 65535, 1}; glPixelMapusv(GL_PIXEL_MAP_B_TO_B, 4, usi); glGetPixelMapfv(GL_PIXEL_MAP_B_TO_B, f);
        glGetPixelMapuiv(GL_PIXEL_MAP_B_TO_B, u); glGetPixelMapusv(GL_PIXEL_MAP_B_TO_B, us);
        printf("B_TO_B usv {0,32768,65535,1} -> fv %.9g %.9g %.9g %.9g ; uiv %u %u %u %u ; usv %u %u %u %u\n", f[0], f[1], f[2], f[3], u[0], u[1], u[2], u[3], us[0], us[1], us[2], us[3]);
        GLuint ii2[2] = {7, 4000000000u}; glPixelMapuiv(GL_PIXEL_MAP_I_TO_I, 2, ii2); glGetPixelMapfv(GL_PIXEL_MAP_I_TO_I, f); glGetPixelMapusv(GL_PIXEL_MAP_I_TO_I, us); glGetPixelMapuiv(GL_PIXEL_MAP_I_TO_I, u);
        printf("I_TO_I uiv {7,4e9} -> fv %.9g %.9g ; usv %u %u ; uiv %u %u\n", f[0], f[1], us[0], us[1], u[0], u[1]);
        glGetPixelMapfv(0x1234, f); printf("GetPixelMapfv(bogus): %s\n", en(err()));
        GLint sz[2]; glGetIntegerv(GL_PIXEL_MAP_G_TO_G_SIZE, sz); printf("G_TO_G size via glGet: %d\n", sz[0]);
        GLfloat one = 0; glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 1, &one); glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 1, &one); glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 1, &one); glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 1, &one); glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 1, &one);
        /* PixelTransfer state */
        glPixelTransferf(GL_INDEX_SHIFT, 2.7f); GLint is; glGetIntegerv(GL_INDEX_SHIFT, &is); GLfloat isf; glGetFloatv(GL_INDEX_SHIFT, &isf);
        printf("PixelTransferf(INDEX_SHIFT, 2.7) -> %d (%g); ", is, isf);
        glPixelTransferf(GL_INDEX_OFFSET, -1.7f); glGetIntegerv(GL_INDEX_OFFSET, &is); printf("INDEX_OFFSET -1.7 -> %d; ", is);
        glPixelTransferf(GL_MAP_COLOR, 0.25f); GLboolean b; glGetBooleanv(GL_MAP_COLOR, &b); printf("MAP_COLOR 0.25 -> %d\n", b);
        glPixelTransferi(GL_INDEX_SHIFT, 0); glPixelTransferi(GL_INDEX_OFFSET, 0); glPixelTransferi(GL_MAP_COLOR, 0);
        glPixelTransferi(0x1234, 1); printf("PixelTransferi(bogus): %s ; ", en(err()));
        glPixelTransferi(GL_RED_SCALE, 3); GLfloat rs; glGetFloatv(GL_RED_SCALE, &rs); printf("PixelTransferi(RED_SCALE,3) -> %g ; ", rs); glPixelTransferi(GL_RED_SCALE, 1);
        glPixelTransferf(GL_DEPTH_SCALE, -2); glGetFloatv(GL_DEPTH_SCALE, &rs); printf("DEPTH_SCALE -2 -> %g (no clamp)\n", rs); glPixelTransferf(GL_DEPTH_SCALE, 1);
        glPixelZoom(-2.5f, 0); GLfloat z[2]; glGetFloatv(GL_ZOOM_X, &z[0]); glGetFloatv(GL_ZOOM_Y, &z[1]); printf("PixelZoom(-2.5, 0) -> %g %g err %s\n", z[0], z[1], en(err())); glPixelZoom(1, 1);
    }
    /* ---------- 2. DrawPixels / CopyPixels (GPU path) ---------- */
    static unsigned char img[W * H * 4], out[W * H * 4];
    srand(21);
    for (int mode = 0; mode < 3; mode++) {          /* 0 scale/bias, 1 maps, 2 both */
        for (int op = 0; op < 2; op++) {            /* 0 DrawPixels, 1 CopyPixels */
            int n = 0, mf = 0, mu = 0, mc = 0, tot = 0;
            for (int k = 0; k < 40; k++) {
                for (int i = 0; i < W * H * 4; i++) img[i] = rand();
                for (int i = 0; i < 64; i++) img[i] = i * 4;
                int sb = mode != 1, maps = mode != 0;
                if (op == 1) { reset_transfer(); glWindowPos2i(0, 0); glDrawPixels(W, H / 2, GL_RGBA, GL_UNSIGNED_BYTE, img); }
                set_transfer(sb, maps);
                glClearColor(0, 0, 0, 0);
                if (op == 0) { glClear(GL_COLOR_BUFFER_BIT); glWindowPos2i(0, 0); glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, img); }
                else { glWindowPos2i(0, H / 2); glCopyPixels(0, 0, W, H / 2, GL_COLOR); }
                reset_transfer();
                glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, out);
                int npx = op == 0 ? W * H : W * H / 2, off = op == 0 ? 0 : W * H / 2;
                for (int p = 0; p < npx; p++) for (int c = 0; c < 4; c++) {
                    unsigned char v = img[p * 4 + c], g = out[(off + p) * 4 + c];
                    tot++; mf += g == gpu_model(c, v, sb, maps, 1); mu += g == gpu_model(c, v, sb, maps, 0);
                    float cm = cpu_model(c, v, sb, maps); mc += g == rne8(cm);
                }
                n++;
            }
            printf("%s %-18s: %d images, components exact: GPU-model fused %d/%d, GPU-model unfused %d, CPU-model %d\n", op ? "CopyPixels" : "DrawPixels",
                   mode == 0 ? "scale/bias" : mode == 1 ? "MAP_COLOR" : "scale/bias+MAP", n, mf, tot, mu, mc);
        }
    }
    /* ---------- 3. ReadPixels and TexImage (CPU path) ---------- */
    for (int mode = 0; mode < 3; mode++) {
        int sb = mode != 1, maps = mode != 0;
        int mfl_nc = 0, tot = 0, mub = 0, mfl = 0, mtex = 0, mgpu = 0, ttot = 0;
        for (int k = 0; k < 40; k++) {
            for (int i = 0; i < W * H * 4; i++) img[i] = rand();
            for (int i = 0; i < 64; i++) img[i] = i * 4;
            reset_transfer(); glWindowPos2i(0, 0); glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, img);
            set_transfer(sb, maps);
            static float fo[W * H * 4];
            glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, out);
            glReadPixels(0, 0, W, H, GL_RGBA, GL_FLOAT, fo);
            for (int p = 0; p < W * H; p++) for (int c = 0; c < 4; c++) {
                float m = cpu_model(c, img[p * 4 + c], sb, maps);
                tot++; mub += out[p * 4 + c] == rne8(m); mfl += fbits(fo[p * 4 + c]) == fbits(m);
                float mnc = (float)img[p * 4 + c] * (1.0f / 255.0f); if (sb) mnc = mnc * sc[c] + bi[c];
                if (maps) { float r = cl01(mnc); mnc = mapv[c][(int)rintf(r * (float)(msize[c] - 1))]; }
                mfl_nc += fbits(fo[p * 4 + c]) == fbits(mnc);
            }
            /* TexImage with the same transfer, then sample texel-exactly */
            GLuint tex; glGenTextures(1, &tex); glBindTexture(GL_TEXTURE_2D, tex);
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, W, H, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
            reset_transfer();
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST); glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE); glEnable(GL_TEXTURE_2D);
            glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 1, 0, 1, -1, 1); glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glViewport(0, 0, W, H);
            glBegin(GL_QUADS); glTexCoord2f(0, 0); glVertex2f(0, 0); glTexCoord2f(1, 0); glVertex2f(1, 0); glTexCoord2f(1, 1); glVertex2f(1, 1); glTexCoord2f(0, 1); glVertex2f(0, 1); glEnd();
            glDisable(GL_TEXTURE_2D); glDeleteTextures(1, &tex);
            glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, out);
            for (int p = 0; p < W * H; p++) for (int c = 0; c < 4; c++) {
                ttot++; mtex += out[p * 4 + c] == rne8(cpu_model(c, img[p * 4 + c], sb, maps)); mgpu += out[p * 4 + c] == gpu_model(c, img[p * 4 + c], sb, maps, 1);
            }
        }
        printf("ReadPixels %-18s: FLOAT bits without final clamp %d/%d\n", mode == 0 ? "scale/bias" : mode == 1 ? "MAP_COLOR" : "scale/bias+MAP", mfl_nc, tot);
        printf("ReadPixels %-18s: components exact: UNSIGNED_BYTE %d/%d, FLOAT bits %d/%d (CPU model: c*(1/255)*scale+bias unfused, map[lroundeven(clamp(c)*(size-1))], clamp)\n",
               mode == 0 ? "scale/bias" : mode == 1 ? "MAP_COLOR" : "scale/bias+MAP", mub, tot, mfl, tot);
        printf("TexImage2D %-18s: texels exact vs CPU model %d/%d (vs GPU model %d)\n", mode == 0 ? "scale/bias" : mode == 1 ? "MAP_COLOR" : "scale/bias+MAP", mtex, ttot, mgpu);
    }
    reset_transfer();
    /* ---------- 4. COLOR_INDEX DrawPixels ---------- */
    {
        GLfloat r[4] = {0.0f, 0.25f, 0.5f, 1.0f}, g[4] = {1, 0.75f, 0.5f, 0}, b[2] = {0.2f, 0.8f}, a[1] = {0.6f};
        glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, r); glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 4, g); glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 2, b); glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 1, a);
        GLubyte idx[8] = {0, 1, 2, 3, 4, 5, 6, 255};
        glClear(GL_COLOR_BUFFER_BIT); glWindowPos2i(0, 0); glDrawPixels(8, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, idx);
        printf("COLOR_INDEX ubyte 0..6,255 with I_TO_R{0,.25,.5,1} I_TO_G{1,.75,.5,0} I_TO_B{.2,.8} I_TO_A{.6}: %s\n  ", en(err()));
        for (int x = 0; x < 8; x++) { unsigned char c[4]; rd(x, 0, c); printf("(%d,%d,%d,%d) ", c[0], c[1], c[2], c[3]); } printf("\n");
        glPixelTransferi(GL_INDEX_SHIFT, 1); glPixelTransferi(GL_INDEX_OFFSET, 1);
        glClear(GL_COLOR_BUFFER_BIT); glWindowPos2i(0, 0); glDrawPixels(8, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, idx);
        printf("  with INDEX_SHIFT 1, INDEX_OFFSET 1: ");
        for (int x = 0; x < 4; x++) { unsigned char c[4]; rd(x, 0, c); printf("(%d,%d,%d,%d) ", c[0], c[1], c[2], c[3]); } printf("\n");
        glPixelTransferi(GL_INDEX_SHIFT, 0); glPixelTransferi(GL_INDEX_OFFSET, 0);
        GLfloat i_to_i[4] = {3, 2, 1, 0}; glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 4, i_to_i); glPixelTransferi(GL_MAP_COLOR, 1);
        glClear(GL_COLOR_BUFFER_BIT); glWindowPos2i(0, 0); glDrawPixels(8, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, idx);
        printf("  with MAP_COLOR and I_TO_I{3,2,1,0}: ");
        for (int x = 0; x < 4; x++) { unsigned char c[4]; rd(x, 0, c); printf("(%d,%d,%d,%d) ", c[0], c[1], c[2], c[3]); } printf("\n");
        glPixelTransferi(GL_MAP_COLOR, 0);
        GLfloat fi[4] = {1.7f, 2.5f, -1.0f, 3.99f};
        glClear(GL_COLOR_BUFFER_BIT); glWindowPos2i(0, 0); glDrawPixels(4, 1, GL_COLOR_INDEX, GL_FLOAT, fi);
        printf("  FLOAT indices 1.7,2.5,-1,3.99: ");
        for (int x = 0; x < 4; x++) { unsigned char c[4]; rd(x, 0, c); printf("(%d,%d,%d,%d) ", c[0], c[1], c[2], c[3]); } printf("\n");
        GLubyte bm[1] = {0xA0};
        glClear(GL_COLOR_BUFFER_BIT); glWindowPos2i(0, 0); glDrawPixels(4, 1, GL_COLOR_INDEX, GL_BITMAP, bm);
        printf("  GL_BITMAP 1010 (%s): ", en(err()));
        for (int x = 0; x < 4; x++) { unsigned char c[4]; rd(x, 0, c); printf("(%d,%d,%d,%d) ", c[0], c[1], c[2], c[3]); } printf("\n");
        glPixelTransferf(GL_RED_SCALE, 0.5f);
        glClear(GL_COLOR_BUFFER_BIT); glWindowPos2i(0, 0); glDrawPixels(4, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, idx);
        printf("  with RED_SCALE .5 (scale/bias not applied to index draws?): ");
        for (int x = 0; x < 4; x++) { unsigned char c[4]; rd(x, 0, c); printf("(%d,%d,%d,%d) ", c[0], c[1], c[2], c[3]); } printf("\n");
        glPixelTransferf(GL_RED_SCALE, 1);
        GLfloat z = 0; glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 1, &z); glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 1, &z); glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 1, &z); glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 1, &z);
        glClear(GL_COLOR_BUFFER_BIT); glWindowPos2i(0, 0); glDrawPixels(2, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, idx + 2);
        printf("  default maps (size 1, value 0): %s %08x\n", en(err()), rd32(0, 0));
        unsigned char rb[8]; glReadPixels(0, 0, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, rb); printf("ReadPixels(GL_COLOR_INDEX) on RGBA: %s\n", en(err()));
    }
    /* ---------- 5. stencil / depth readback with transfer ---------- */
    {
        GLubyte s[4] = {1, 2, 3, 200};
        glClearStencil(0); glClear(GL_STENCIL_BUFFER_BIT); glWindowPos2i(0, 0); glDrawPixels(4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
        glPixelTransferi(GL_INDEX_SHIFT, 2); glPixelTransferi(GL_INDEX_OFFSET, 1);
        GLubyte r[4]; GLuint ru[4]; glReadPixels(0, 0, 4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, r); glReadPixels(0, 0, 4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_INT, ru);
        printf("ReadPixels STENCIL {1,2,3,200} with SHIFT 2 OFFSET 1: ubyte %u %u %u %u ; uint %u %u %u %u\n", r[0], r[1], r[2], r[3], ru[0], ru[1], ru[2], ru[3]);
        glPixelTransferi(GL_INDEX_SHIFT, 0); glPixelTransferi(GL_INDEX_OFFSET, 0);
        GLfloat m[4] = {10, 20, 30, 40}; glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 4, m); glPixelTransferi(GL_MAP_STENCIL, 1);
        glReadPixels(0, 0, 4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, r);
        printf("ReadPixels STENCIL with MAP_STENCIL {10,20,30,40}: %u %u %u %u\n", r[0], r[1], r[2], r[3]);
        glPixelTransferi(GL_MAP_STENCIL, 0);
        float zf[2] = {0.25f, 0.8f}; glEnable(GL_DEPTH_TEST); glDepthFunc(GL_ALWAYS); glWindowPos2i(0, 0); glDrawPixels(2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, zf); glDisable(GL_DEPTH_TEST);
        glPixelTransferf(GL_DEPTH_SCALE, 2); glPixelTransferf(GL_DEPTH_BIAS, -0.1f);
        GLfloat o[2]; GLuint ou[2]; GLushort os[2]; glReadPixels(0, 0, 2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, o); glReadPixels(0, 0, 2, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, ou); glReadPixels(0, 0, 2, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, os);
        printf("ReadPixels DEPTH {.25,.8} with DEPTH_SCALE 2 BIAS -.1: float %.9g %.9g ; uint %08x %08x ; ushort %u %u\n", o[0], o[1], ou[0], ou[1], os[0], os[1]);
        glPixelTransferf(GL_DEPTH_SCALE, 1); glPixelTransferf(GL_DEPTH_BIAS, 0);
    }
    ctx_close();
    return 0;
}
