/* run: gcc -O1 -ffp-contract=off -fwrapv -o p_accum p_accum.c -lOSMesa -lGL -lm && LP_NUM_THREADS=0 ./p_accum > p_accum.out 2>&1
 * Accumulation buffer (main/accum.c, RGBA_SNORM16): bits, ClearAccum clamp, clear, ACCUM/LOAD/
 * RETURN/MULT/ADD arithmetic vs an exact C model on random sequences, scissor/colormask, errors. */
#include "pp.h"
#define W 32
#define H 16
static short acc[W * H * 4];
static float frand(float a, float b) { return a + (b - a) * (float)rand() / (float)RAND_MAX; }
static short f2s(float c) { return (short)((((int)(65535.0F * c)) - 1) / 2); }          /* FLOAT_TO_SHORT */
static void m_clear(const float *cc, int x0, int y0, int x1, int y1) {
    for (int y = y0; y < y1; y++) for (int x = x0; x < x1; x++) for (int c = 0; c < 4; c++) acc[(y * W + x) * 4 + c] = f2s(cc[c]);
}
static void m_op(GLenum op, float v, const unsigned char *fb, int x0, int y0, int x1, int y1) {
    for (int y = y0; y < y1; y++) for (int x = x0; x < x1; x++) for (int c = 0; c < 4; c++) {
        short *a = &acc[(y * W + x) * 4 + c]; float col = (float)fb[(y * W + x) * 4 + c] * (1.0f / 255.0f);
        switch (op) {
        case GL_ADD: if (v != 0.0f) *a = (short)(*a + (short)(v * 32767.0f)); break;
        case GL_MULT: if (v != 1.0f) *a = (short)(int)(*a * v); break;
        case GL_ACCUM: if (v != 0.0f) *a = (short)(*a + (short)(int)(col * (v * 32767.0f))); break;
        case GL_LOAD: *a = (short)(int)(col * (v * 32767.0f)); break;
        }
    }
}
static unsigned char m_ret(short a, float v) { float f = a * (v / 32767.0f); if (!(f > 0)) f = 0; if (f > 1) f = 1; return (unsigned char)lrintf(f * 255.0f); }
int main(void) {
    ctx_open(W, H);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1); glPixelStorei(GL_PACK_ALIGNMENT, 1);
    GLint ab[4]; glGetIntegerv(GL_ACCUM_RED_BITS, &ab[0]); glGetIntegerv(GL_ACCUM_GREEN_BITS, &ab[1]); glGetIntegerv(GL_ACCUM_BLUE_BITS, &ab[2]); glGetIntegerv(GL_ACCUM_ALPHA_BITS, &ab[3]);
    printf("accumBits 16 context: GL_ACCUM_RED/GREEN/BLUE/ALPHA_BITS = %d %d %d %d\n", ab[0], ab[1], ab[2], ab[3]);
    GLfloat cc[4]; glGetFloatv(GL_ACCUM_CLEAR_VALUE, cc); printf("initial ACCUM_CLEAR_VALUE %g %g %g %g\n", cc[0], cc[1], cc[2], cc[3]);
    glClearAccum(2.0f, -3.0f, 0.5f, -0.25f); glGetFloatv(GL_ACCUM_CLEAR_VALUE, cc); printf("ClearAccum(2,-3,.5,-.25) -> %g %g %g %g\n", cc[0], cc[1], cc[2], cc[3]);
    GLint ci[4]; glGetIntegerv(GL_ACCUM_CLEAR_VALUE, ci); printf("   as integers: %d %d %d %d\n", ci[0], ci[1], ci[2], ci[3]);
    /* errors */
    glAccum(0x1234, 1); printf("Accum(bogus op) -> %s\n", en(err()));
    glAccum(GL_MULT, -5); printf("Accum(MULT, -5) -> %s (no range check)\n", en(err()));
    glBegin(GL_POINTS); glAccum(GL_ACCUM, 1); glEnd(); printf("Accum inside Begin/End -> %s\n", en(err()));
    /* clear values */
    {
        float vals[] = {0.5f, 1.0f, -1.0f, 0.0f, 0.25f, -0.5f, 0.001f, 0.7f};
        for (unsigned i = 0; i < 8; i += 4) {
            glClearAccum(vals[i], vals[i + 1], vals[i + 2], vals[i + 3]); glClear(GL_ACCUM_BUFFER_BIT);
            glClearColor(0, 0, 0, 0); glClear(GL_COLOR_BUFFER_BIT);
            glAccum(GL_RETURN, 1.0f); unsigned char p[4]; rd(0, 0, p);
            printf("ClearAccum(%g,%g,%g,%g), RETURN 1.0 -> %d %d %d %d ; model %d %d %d %d\n", vals[i], vals[i + 1], vals[i + 2], vals[i + 3], p[0], p[1], p[2], p[3],
                   m_ret(f2s(vals[i]), 1), m_ret(f2s(vals[i + 1]), 1), m_ret(f2s(vals[i + 2]), 1), m_ret(f2s(vals[i + 3]), 1));
        }
    }
    /* random sequences */
    {
        static unsigned char img[W * H * 4], fb[W * H * 4], out[W * H * 4];
        srand(4);
        int cases = 400, exact = 0; long badc = 0, totc = 0;
        GLenum ops[4] = {GL_ACCUM, GL_LOAD, GL_MULT, GL_ADD};
        for (int k = 0; k < cases; k++) {
            float c4[4] = {frand(-1, 1), frand(-1, 1), frand(-1, 1), frand(-1, 1)};
            glDisable(GL_SCISSOR_TEST); glColorMask(1, 1, 1, 1);
            glClearAccum(c4[0], c4[1], c4[2], c4[3]); glClear(GL_ACCUM_BUFFER_BIT); m_clear(c4, 0, 0, W, H);
            int nops = 1 + rand() % 6, ok = 1;
            for (int o = 0; o < nops; o++) {
                for (int i = 0; i < W * H * 4; i++) img[i] = rand();
                glDisable(GL_SCISSOR_TEST); glWindowPos2i(0, 0); glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, img);
                glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, fb);
                int sc = rand() % 3 == 0; int sx0 = rand() % W, sy0 = rand() % H, sx1 = sx0 + 1 + rand() % (W - sx0), sy1 = sy0 + 1 + rand() % (H - sy0);
                if (sc) { glEnable(GL_SCISSOR_TEST); glScissor(sx0, sy0, sx1 - sx0, sy1 - sy0); } else { sx0 = 0; sy0 = 0; sx1 = W; sy1 = H; }
                GLenum op = ops[rand() % 4]; float v = rand() % 3 ? frand(-1.5f, 1.5f) : (float)(rand() % 5) * 0.5f - 1.0f;
                if (op == GL_MULT) v = frand(-2, 2);
                glAccum(op, v); m_op(op, v, fb, sx0, sy0, sx1, sy1);
            }
            /* return with a random value, colormask and scissor */
            glDisable(GL_SCISSOR_TEST);
            glClearColor(0.1f, 0.2f, 0.3f, 0.4f); glClear(GL_COLOR_BUFFER_BIT); glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, fb);
            int sc = rand() % 3 == 0; int sx0 = rand() % W, sy0 = rand() % H, sx1 = sx0 + 1 + rand() % (W - sx0), sy1 = sy0 + 1 + rand() % (H - sy0);
            if (sc) { glEnable(GL_SCISSOR_TEST); glScissor(sx0, sy0, sx1 - sx0, sy1 - sy0); } else { sx0 = 0; sy0 = 0; sx1 = W; sy1 = H; }
            int cm[4] = {1, 1, 1, 1}; if (rand() % 3 == 0) for (int c = 0; c < 4; c++) cm[c] = rand() % 2;
            glColorMask(cm[0], cm[1], cm[2], cm[3]);
            float rv = rand() % 2 ? 1.0f : frand(0.2f, 4);
            glEnable(GL_BLEND); glBlendFunc(GL_ONE, GL_ONE); /* ignored by RETURN? */
            glAccum(GL_RETURN, rv);
            glDisable(GL_BLEND); glColorMask(1, 1, 1, 1); glDisable(GL_SCISSOR_TEST);
            glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, out);
            for (int y = 0; y < H; y++) for (int x = 0; x < W; x++) for (int c = 0; c < 4; c++) {
                int in = x >= sx0 && x < sx1 && y >= sy0 && y < sy1 && cm[c];
                unsigned char want = in ? m_ret(acc[(y * W + x) * 4 + c], rv) : fb[(y * W + x) * 4 + c];
                totc++; if (out[(y * W + x) * 4 + c] != want) { badc++; ok = 0; }
            }
            exact += ok;
        }
        printf("random accum sequences (clear, 1-6 random ops incl. scissor, RETURN with random value/colormask/scissor, blending on): %d cases, %d exact, %ld/%ld components differ\n", cases, exact, badc, totc);
    }
    /* wraparound demonstration */
    {
        glClearAccum(0.9f, 0, 0, 0); glClear(GL_ACCUM_BUFFER_BIT); glAccum(GL_ADD, 0.5f);
        glClearColor(0, 0, 0, 0); glClear(GL_COLOR_BUFFER_BIT); glAccum(GL_RETURN, -1.0f); unsigned char p[4]; rd(0, 0, p);
        printf("ClearAccum .9 + ADD .5 (int16 wrap: %d) then RETURN -1: R=%d (wrapped negative*-1 -> %d; saturating would give 0)\n", (short)(f2s(0.9f) + (short)(0.5f * 32767)), p[0], m_ret((short)(f2s(0.9f) + (short)(0.5f * 32767)), -1));
    }
    ctx_close();
    /* no accum buffer */
    {
        OSMesaContext c2 = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL); unsigned char *b2 = calloc(16 * 16, 4);
        OSMesaMakeCurrent(c2, b2, GL_UNSIGNED_BYTE, 16, 16);
        GLint r; glGetIntegerv(GL_ACCUM_RED_BITS, &r);
        glAccum(GL_ACCUM, 1); GLenum e1 = err(); glAccum(0x1234, 1); GLenum e2 = err(); glClear(GL_ACCUM_BUFFER_BIT); GLenum e3 = err();
        printf("accumBits 0 context: ACCUM_RED_BITS %d; glAccum(ACCUM) -> %s; glAccum(bogus) -> %s; glClear(ACCUM_BUFFER_BIT) -> %s\n", r, en(e1), en(e2), en(e3));
        OSMesaDestroyContext(c2); free(b2);
        OSMesaContext c3 = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, NULL); unsigned char *b3 = calloc(16 * 16, 4);
        OSMesaMakeCurrent(c3, b3, GL_UNSIGNED_BYTE, 16, 16); glGetIntegerv(GL_ACCUM_RED_BITS, &r);
        printf("accumBits 8 context: ACCUM_RED_BITS %d\n", r);
        OSMesaDestroyContext(c3); free(b3);
        OSMesaContext c4 = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 32, NULL); unsigned char *b4 = calloc(16 * 16, 4);
        OSMesaMakeCurrent(c4, b4, GL_UNSIGNED_BYTE, 16, 16); glGetIntegerv(GL_ACCUM_RED_BITS, &r);
        printf("accumBits 32 context: ACCUM_RED_BITS %d\n", r);
        OSMesaDestroyContext(c4); free(b4);
    }
    return 0;
}
