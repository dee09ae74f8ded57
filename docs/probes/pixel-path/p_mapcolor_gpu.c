/* run: gcc -O1 -ffp-contract=off -o p_mapcolor_gpu p_mapcolor_gpu.c -lOSMesa -lGL -lm && LP_NUM_THREADS=0 ./p_mapcolor_gpu > p_mapcolor_gpu.out
 * glDrawPixels with GL_MAP_COLOR: with identity maps of size 256 (map[i] = i/255) the output reveals
 * the map index each channel uses.  Image 256x2: R = G = B = A = x (row 0) / R=x,G=255-x,B=x/2,A=255-x (row 1). */
#include "pp.h"
int main(void) {
    ctx_open(256, 4);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    static GLfloat id[256]; for (int i = 0; i < 256; i++) id[i] = i / 255.0f;
    static GLfloat rev[256]; for (int i = 0; i < 256; i++) rev[i] = (255 - i) / 255.0f;
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 256, id); glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 256, id);
    glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 256, id); glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 256, id);
    static GLubyte im[2 * 256 * 4];
    for (int x = 0; x < 256; x++) {
        GLubyte *p = im + x * 4; p[0] = p[1] = p[2] = p[3] = x;
        p = im + (256 + x) * 4; p[0] = x; p[1] = 255 - x; p[2] = x / 2; p[3] = 255 - x;
    }
    for (int pass = 0; pass < 3; pass++) {
        if (pass == 1) { glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 256, rev); printf("\nB_TO_B reversed (map[i] = (255-i)/255):\n"); }
        if (pass == 2) { glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 256, id); glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 256, rev); printf("\nA_TO_A reversed:\n"); }
        glPixelTransferi(GL_MAP_COLOR, 1);
        glClear(GL_COLOR_BUFFER_BIT); glWindowPos2i(0, 0); glDrawPixels(256, 2, GL_RGBA, GL_UNSIGNED_BYTE, im);
        glPixelTransferi(GL_MAP_COLOR, 0);
        for (int row = 0; row < 2; row++) {
            printf("row %d (input %s):\n", row, row ? "R=x G=255-x B=x/2 A=255-x" : "R=G=B=A=x");
            for (int x = 0; x < 256; x += 17) { unsigned char c[4]; rd(x, row, c); printf("  x=%3d -> (%3d,%3d,%3d,%3d)\n", x, c[0], c[1], c[2], c[3]); }
        }
    }
    /* random validation of the model: R,G via the 256x256 map texture; B,A from a fetch of the image
       texture itself at (b', a') returning (image.R, image.G) */
    {
        srand(5);
        static GLubyte img[64 * 64 * 4], out[256 * 4 * 4];
        static float mp[4][256], pmp[4][256]; int ms[4], pms[4] = {1, 1, 1, 1}; long hyp[5] = {0, 0, 0, 0, 0}, okA = 0, okG = 0, okB = 0, okAl = 0, okprev = 0, tot_sb[2] = {0, 0}, ok_sb[2] = {0, 0}; int dbg = 0; memset(pmp, 0, sizeof pmp);
        GLenum M[4] = {GL_PIXEL_MAP_R_TO_R, GL_PIXEL_MAP_G_TO_G, GL_PIXEL_MAP_B_TO_B, GL_PIXEL_MAP_A_TO_A};
        long tot = 0, ok[4] = {0, 0, 0, 0};
        for (int k = 0; k < 60; k++) {
            int w = 1 + rand() % 64, h = 1 + rand() % 4;
            for (int i = 0; i < w * h * 4; i++) img[i] = rand();
            memcpy(pmp, mp, sizeof mp); memcpy(pms, ms, sizeof ms);
            for (int c = 0; c < 4; c++) { ms[c] = 1 + rand() % 256; for (int i = 0; i < ms[c]; i++) mp[c][i] = rand() / (float)RAND_MAX; glPixelMapfv(M[c], ms[c], mp[c]); }
            int sb = k & 1; float sc = sb ? 0.5f + rand() / (float)RAND_MAX : 1, bi = sb ? -0.2f + 0.4f * rand() / (float)RAND_MAX : 0;
            glPixelTransferf(GL_RED_SCALE, sc); glPixelTransferf(GL_GREEN_SCALE, sc); glPixelTransferf(GL_BLUE_SCALE, sc); glPixelTransferf(GL_ALPHA_SCALE, sc);
            glPixelTransferf(GL_RED_BIAS, bi); glPixelTransferf(GL_GREEN_BIAS, bi); glPixelTransferf(GL_BLUE_BIAS, bi); glPixelTransferf(GL_ALPHA_BIAS, bi);
            glPixelTransferi(GL_MAP_COLOR, 1);
            glClear(GL_COLOR_BUFFER_BIT); glWindowPos2i(0, 0); glDrawPixels(w, h, GL_RGBA, GL_UNSIGNED_BYTE, img);
            glPixelTransferi(GL_MAP_COLOR, 0);
            raw_begin(); glReadPixels(0, 0, 256, 4, GL_RGBA, GL_UNSIGNED_BYTE, out); raw_end();
            for (int r = 0; r < h; r++) for (int c = 0; c < w; c++) {
                const GLubyte *p = img + (r * w + c) * 4, *o = out + (r * 256 + c) * 4;
                float v[4]; for (int q = 0; q < 4; q++) v[q] = (float)p[q] * (1.0f / 255.0f) * sc + bi;
                int e[4];
                for (int q = 0; q < 2; q++) { int j = (int)floorf(v[q] * 256.0f); if (j < 0) j = 0; if (j > 255) j = 255; e[q] = (int)lrintf(mp[q][j * ms[q] / 256] * 255.0f); }
                int tc = (int)floorf(v[2] * (float)w), tr = (int)floorf(v[3] * (float)h);
                if (tc < 0) tc = 0; if (tc > w - 1) tc = w - 1; if (tr < 0) tr = 0; if (tr > h - 1) tr = h - 1;
                const GLubyte *t = img + (tr * w + tc) * 4;
                e[2] = t[0]; e[3] = t[1];
                tot++; for (int q = 0; q < 4; q++) ok[q] += o[q] == e[q];
                tot_sb[sb]++; ok_sb[sb] += o[0] == e[0];
                if (sb) { for (int hh = 0; hh < 5; hh++) { float u = (float)p[0] * (1.0f / 255.0f);
                        float vv = hh == 0 ? u * sc + bi : hh == 1 ? u * bi + sc : hh == 2 ? u : hh == 3 ? u * sc : u + bi;
                        int j = (int)floorf(vv * 256.0f); if (j < 0) j = 0; if (j > 255) j = 255; hyp[hh] += o[0] == (int)lrintf(mp[0][j * ms[0] / 256] * 255.0f); } }
                if (sb) { /* hypothesis: lookup with the unscaled value, then scale/bias the looked-up value */
                    float u = (float)p[0] * (1.0f / 255.0f); int j = (int)floorf(u * 256.0f); if (j > 255) j = 255;
                    float m = mp[0][j * ms[0] / 256]; m = (float)lrintf(m * 255.0f) / 255.0f; float f = m * sc + bi; f = f < 0 ? 0 : f > 1 ? 1 : f;
                    okA += o[0] == (int)lrintf(f * 255.0f);
                    /* G likewise, B/A: image.R/G at (b,a) unscaled then scaled */
                    u = (float)p[1] * (1.0f / 255.0f); j = (int)floorf(u * 256.0f); if (j > 255) j = 255;
                    m = mp[1][j * ms[1] / 256]; m = (float)lrintf(m * 255.0f) / 255.0f; f = m * sc + bi; f = f < 0 ? 0 : f > 1 ? 1 : f;
                    okG += o[1] == (int)lrintf(f * 255.0f);
                    int tc2 = (int)floorf((float)p[2] / 255.0f * (float)w), tr2 = (int)floorf((float)p[3] / 255.0f * (float)h);
                    if (tc2 > w - 1) tc2 = w - 1; if (tr2 > h - 1) tr2 = h - 1;
                    const GLubyte *t2 = img + (tr2 * w + tc2) * 4;
                    f = (float)t2[0] / 255.0f * sc + bi; f = f < 0 ? 0 : f > 1 ? 1 : f; okB += o[2] == (int)lrintf(f * 255.0f);
                    f = (float)t2[1] / 255.0f * sc + bi; f = f < 0 ? 0 : f > 1 ? 1 : f; okAl += o[3] == (int)lrintf(f * 255.0f);
                }
                if (o[0] != e[0] && dbg++ < 4) printf("  dbg k=%d sb=%d w=%d h=%d r=%d v=%.6f ms=%d got %d exp %d\n", k, sb, w, h, p[0], v[0], ms[0], o[0], e[0]);
                { int j = (int)floorf(v[0] * 256.0f); if (j < 0) j = 0; if (j > 255) j = 255; okprev += k > 0 && o[0] == (int)lrintf(pmp[0][j * pms[0] / 256] * 255.0f); }
            }
        }
        glPixelTransferf(GL_RED_SCALE, 1); glPixelTransferf(GL_GREEN_SCALE, 1); glPixelTransferf(GL_BLUE_SCALE, 1); glPixelTransferf(GL_ALPHA_SCALE, 1);
        glPixelTransferf(GL_RED_BIAS, 0); glPixelTransferf(GL_GREEN_BIAS, 0); glPixelTransferf(GL_BLUE_BIAS, 0); glPixelTransferf(GL_ALPHA_BIAS, 0);
        printf("\nrandom MAP_COLOR DrawPixels (60 images, random maps, half with scale/bias), %ld pixels: model exact R %ld, G %ld, B(image.R at (b',a')) %ld, A(image.G at (b',a')) %ld; R exact with the PREVIOUS image's maps: %ld; R exact without scale/bias %ld/%ld, with %ld/%ld; with scale/bias, hypothesis 'look up unscaled c, then out = map*scale+bias' (B,A: image.R/G at unscaled (b,a), then scaled): R %ld G %ld B %ld A %ld\n", tot, ok[0], ok[1], ok[2], ok[3], okprev, ok_sb[0], tot_sb[0], ok_sb[1], tot_sb[1], okA, okG, okB, okAl);
        printf("R with scale/bias, index from: c*s+b %ld, c*b+s %ld, c %ld, c*s %ld, c+b %ld\n", hyp[0], hyp[1], hyp[2], hyp[3], hyp[4]);
    }
    ctx_close();
    return 0;
}
