/* run: gcc -O1 -ffp-contract=off -o p_model_validate p_model_validate.c -lOSMesa -lGLU -lGL -lm && (LP_NUM_THREADS=0 ./p_model_validate 3000; ./p_model_validate 3000 256 256; LP_NUM_THREADS=0 ./p_model_validate 2000 97 61) > p_model_validate.out
 * Validates pixel_model.h against llvmpipe: (1) glDrawPixels with random raster positions, sizes and
 * zooms (inside the window, and partly outside), each pixel's coverage and texel; (2) sequences of
 * glBitmap calls with random unpack state, origins, moves. */
#include "pp.h"
#include "pixel_model.h"
static int FW = 200;
static int FH = 150;
static float frand(float a, float b) { return a + (b - a) * (float)rand() / (float)RAND_MAX; }
static float pick_zoom(void) {
    int r = rand() % 6;
    static const float nice[] = {1, 2, 3, 4, 0.5f, 1.5f, 2.5f, 0.25f, 0.75f, 1.25f, 3.5f, 1.0f / 3, 2.0f / 3};
    float z;
    if (r < 2) z = nice[rand() % 13];
    else if (r < 4) z = frand(0.1f, 4);
    else z = (float)(rand() % 64 + 1) / 16.0f;
    return rand() % 3 == 0 ? -z : z;
}
static unsigned char fb[512 * 512 * 4];
int main(int argc, char **argv) {
    int N = argc > 1 ? atoi(argv[1]) : 1000;
    if (argc > 3) { FW = atoi(argv[2]); FH = atoi(argv[3]); }
    printf("window %dx%d\n", FW, FH);
    ctx_open(FW, FH);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    static unsigned char img[64 * 64 * 4];
    for (int pass = 0; pass < 2; pass++) {
        srand(11 + pass);
        int exact = 0, bad_cov = 0, bad_tex = 0, ncases = 0, zoom1 = 0, naive_exact = 0; long cov_px = 0, naive_bad = 0;
        for (int k = 0; k < N; k++) {
            int w = 1 + rand() % 24, h = 1 + rand() % 24;
            float zx = pick_zoom(), zy = pick_zoom();
            if (k % 10 == 0) zx = zy = 1;
            float rx, ry;
            int tries = 0;
            for (;;) {
                int r = rand() % 3;
                rx = r == 0 ? (float)(rand() % FW) + 0.5f : r == 1 ? (float)(rand() % FW) : frand(0, FW);
                ry = rand() % 2 ? (float)(rand() % FH) + 0.5f : frand(0, FH);
                float x = (float)lroundf(rx), y = (float)lroundf(ry);
                float x1 = x + w * zx, y1 = y + h * zy;
                int inside = fminf(x, x1) >= 0 && fmaxf(x, x1) <= FW && fminf(y, y1) >= 0 && fmaxf(y, y1) <= FH;
                if (pass == 0 ? inside : !inside) break;
                if (++tries > 1000) break;
            }
            ncases++; zoom1 += (zx == 1 && zy == 1);
            for (int r = 0; r < h; r++) for (int c = 0; c < w; c++) { unsigned char *p = img + (r * w + c) * 4; p[0] = c + 1; p[1] = r + 1; p[2] = 0x80; p[3] = 255; }
            glClearColor(0, 0, 0, 0); glClear(GL_COLOR_BUFFER_BIT);
            glWindowPos2f(rx, ry); glPixelZoom(zx, zy);
            glDrawPixels(w, h, GL_RGBA, GL_UNSIGNED_BYTE, img);
            glReadPixels(0, 0, FW, FH, GL_RGBA, GL_UNSIGNED_BYTE, fb);
            PmDraw D; pm_drawpixels_setup(&D, FW, FH, rx, ry, w, h, zx, zy);
            int ok = 1, shown = 0;
            for (int j = 0; j < FH; j++) for (int i = 0; i < FW; i++) {
                const unsigned char *p = fb + (j * FW + i) * 4;
                int col, row, m = pm_drawpixels_pixel(&D, i, j, &col, &row);
                int g = p[2] == 0x80;
                cov_px += g;
                if (m != g) { ok = 0; bad_cov++; if (shown++ < 3) printf("  pass%d case %d (w%d h%d rp %.7g,%.7g zoom %.7g,%.7g) COVERAGE px(%d,%d) gl=%d model=%d\n", pass, k, w, h, rx, ry, zx, zy, i, j, g, m); }
                else if (m && (p[0] != col + 1 || p[1] != row + 1)) { ok = 0; bad_tex++; if (shown++ < 3) printf("  pass%d case %d (w%d h%d rp %.7g,%.7g zoom %.7g,%.7g) TEXEL px(%d,%d) gl=(%d,%d) model=(%d,%d)\n", pass, k, w, h, rx, ry, zx, zy, i, j, p[0] - 1, p[1] - 1, col, row); }
            }
            exact += ok;
            /* naive double-precision model for comparison: centre-in-rectangle, texel = floor((centre - x0)/zoom) */
            {
                double X0 = lround(rx), Y0 = lround(ry), X1 = X0 + w * (double)zx, Y1 = Y0 + h * (double)zy;
                int nok = 1;
                for (int j = 0; j < FH; j++) for (int i = 0; i < FW; i++) {
                    const unsigned char *p = fb + (j * FW + i) * 4;
                    double cx = i + 0.5, cy = j + 0.5; int m = 0, col = 0, row = 0;
                    if (zx == 1 && zy == 1) { m = i >= X0 && i < X0 + w && j >= Y0 && j < Y0 + h; col = i - (int)X0; row = j - (int)Y0; }
                    else if (cx >= fmin(X0, X1) && cx < fmax(X0, X1) && cy >= fmin(Y0, Y1) && cy < fmax(Y0, Y1)) {
                        m = 1; col = (int)floor((cx - X0) / zx); row = (int)floor((cy - Y0) / zy);
                        if (col < 0) col = 0; if (col >= w) col = w - 1; if (row < 0) row = 0; if (row >= h) row = h - 1;
                    }
                    int g = p[2] == 0x80;
                    if (m != g || (m && (p[0] != col + 1 || p[1] != row + 1))) { naive_bad++; nok = 0; }
                }
                naive_exact += nok;
            }
        }
        printf("  (naive double model 'centre in [x0,x1) x [y0,y1), texel floor((centre-x0)/zoom)': %d/%d cases exact, %ld pixels differ)\n", naive_exact, ncases, naive_bad);
        printf("DrawPixels %s: %d cases (%d with zoom 1,1), %d bit-exact; mismatched pixels: coverage %d, texel %d (of %ld covered)\n",
               pass == 0 ? "quad inside window" : "quad partly outside window", ncases, zoom1, exact, bad_cov, bad_tex, cov_px);
    }
    glPixelZoom(1, 1);
    /* bitmaps */
    {
        srand(99);
        int exact = 0, bad = 0, rp_ok = 0;
        static unsigned char bits[4096];
        static unsigned char expect[512 * 512];
        for (int k = 0; k < N; k++) {
            glClearColor(0, 0, 0, 0); glClear(GL_COLOR_BUFFER_BIT);
            memset(expect, 0, sizeof expect);
            float rx = frand(-20, FW), ry = frand(-20, FH);
            if (rand() % 3 == 0) rx = (float)(int)rx - (rand() % 2 ? 0.00005f : 0.0002f);
            glColor3f(1, 1, 1);
            glWindowPos2f(rx, ry);
            float mrx = rx, mry = ry;
            int nb = 1 + rand() % 6;
            for (int b = 0; b < nb; b++) {
                Unpack u = {rand() % 2, rand() % 2, 0, rand() % 3, rand() % 10, 1 << (rand() % 4)};
                int w = 1 + rand() % 40, h = 1 + rand() % (rand() % 4 == 0 ? 40 : 16);
                u.row_length = rand() % 2 ? 0 : w + rand() % 20;
                for (int i = 0; i < (int)sizeof bits; i++) bits[i] = rand();
                float xo = rand() % 2 ? 0 : frand(-3, 3), yo = rand() % 2 ? 0 : frand(-3, 3);
                float xm = rand() % 2 ? (float)(rand() % 20) : frand(-10, 20), ym = rand() % 3 ? 0 : frand(-10, 10);
                glPixelStorei(GL_UNPACK_SWAP_BYTES, u.swap); glPixelStorei(GL_UNPACK_LSB_FIRST, u.lsb_first);
                glPixelStorei(GL_UNPACK_ROW_LENGTH, u.row_length); glPixelStorei(GL_UNPACK_SKIP_ROWS, u.skip_rows);
                glPixelStorei(GL_UNPACK_SKIP_PIXELS, u.skip_pixels); glPixelStorei(GL_UNPACK_ALIGNMENT, u.alignment);
                glBitmap(w, h, xo, yo, xm, ym, bits);
                int bx, by; pm_bitmap_origin(mrx, mry, xo, yo, &bx, &by);
                for (int r = 0; r < h; r++) for (int c = 0; c < w; c++)
                    if (pm_bitmap_bit(bits, w, &u, c, r)) { int X = bx + c, Y = by + r; if (X >= 0 && Y >= 0 && X < FW && Y < FH) expect[Y * FW + X] = 1; }
                pm_bitmap_advance(&mrx, &mry, xm, ym);
            }
            float p[4]; glGetFloatv(GL_CURRENT_RASTER_POSITION, p);
            rp_ok += fbits(p[0]) == fbits(mrx) && fbits(p[1]) == fbits(mry);
            glReadPixels(0, 0, FW, FH, GL_RGBA, GL_UNSIGNED_BYTE, fb);
            int ok = 1;
            for (int i = 0; i < FW * FH; i++) { int g = fb[i * 4] == 255; if (g != expect[i]) { ok = 0; bad++; } }
            exact += ok;
        }
        printf("Bitmap sequences: %d cases (1-6 bitmaps each, random unpack state/orig/move, incl. invalid-free partial off-screen), %d bit-exact, %d mismatched pixels; raster position after the sequence exact in %d\n", N, exact, bad, rp_ok);
        glPixelStorei(GL_UNPACK_SWAP_BYTES, 0); glPixelStorei(GL_UNPACK_LSB_FIRST, 0); glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 0); glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0); glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    }
    ctx_close();
    return 0;
}
