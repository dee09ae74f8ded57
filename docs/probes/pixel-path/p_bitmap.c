/* run: gcc -O1 -o p_bitmap p_bitmap.c -lOSMesa -lGLU -lGL -lm && LP_NUM_THREADS=0 ./p_bitmap > p_bitmap.out
 * glBitmap: position rule, unpack state, raster advance, fragment values, per-fragment ops, bitmap cache. */
#include "pp.h"
static void rp(float *p) { glGetFloatv(GL_CURRENT_RASTER_POSITION, p); }
static void reset_unpack(void) {
    glPixelStorei(GL_UNPACK_SWAP_BYTES, 0); glPixelStorei(GL_UNPACK_LSB_FIRST, 0); glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0); glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0); glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}
/* covered pixels (non-black) listed as bounding box + pattern */
static void show(const char *what, int x0, int y0, int w, int h) {
    printf("%s\n", what); dump_rect(x0, y0, w, h, 0);
}
int main(void) {
    ctx_open(64, 48);
    ortho_window();
    static const GLubyte pat[] = {0xF0, 0x81, 0x80, 0x01, 0xAA, 0x55, 0xFF, 0x00, 0xC3, 0x3C, 0x12, 0x34, 0x56, 0x78, 0x9A, 0xBC};
    float p[4];
    /* 1. basic placement, 8x3 rows bottom-up, ALIGNMENT 1 */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    clear_all(); glColor3f(1, 1, 1);
    glRasterPos2f(10.3f, 5.7f); glBitmap(8, 3, 0, 0, 0, 0, pat);
    show("1. RasterPos(10.3,5.7) Bitmap 8x3 rows F0,81,80 (bottom first), window x 8..19 y 4..9:", 8, 4, 12, 6);
    /* 2. floor with epsilon */
    struct { float rx, ry, xo, yo; } cs[] = {{9.99995f, 5, 0, 0}, {9.9998f, 5, 0, 0}, {10, 5, 0.5f, 0}, {10, 5, -0.5f, 0}, {10.5f, 5.5f, 0, 0}, {10, 5, 0.0001f, 0}, {10, 5, 0.00011f, 0}, {10, 5, 1.25f, -2.75f}};
    for (unsigned i = 0; i < sizeof cs / sizeof cs[0]; i++) {
        clear_all(); glRasterPos2f(cs[i].rx, cs[i].ry); rp(p);
        glBitmap(1, 1, cs[i].xo, cs[i].yo, 0, 0, (const GLubyte *)"\x80");
        int fx = -1, fy = -1; for (int y = 0; y < 12; y++) for (int x = 0; x < 16; x++) if (rd32(x, y)) { fx = x; fy = y; }
        printf("2. rasterpos (%.7g,%.7g) xorig %.7g yorig %.7g -> pixel (%d,%d)   floor(rp+1e-4-orig)=(%d,%d)\n", p[0], p[1], cs[i].xo, cs[i].yo, fx, fy,
               (int)floorf(p[0] + 0.0001f - cs[i].xo), (int)floorf(p[1] + 0.0001f - cs[i].yo));
    }
    /* 3. advance */
    glRasterPos2f(1, 1); glBitmap(0, 0, 0, 0, 2.5f, -0.25f, NULL); rp(p); printf("3. Bitmap(0,0,..,2.5,-0.25,NULL) from (1,1) -> (%.9g, %.9g, %.9g, %.9g)\n", p[0], p[1], p[2], p[3]);
    glBitmap(0, 0, 0, 0, 0.1f, 0.1f, NULL); rp(p); printf("   +0.1f -> (%.9g, %.9g) [float add: %.9g %.9g]\n", p[0], p[1], 3.5f + 0.1f, 0.75f + 0.1f);
    glBitmap(0, 0, 0, 0, 1000, 0, NULL); rp(p); { GLboolean v; glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &v);
    printf("   +1000 in x -> (%.9g, %.9g) valid=%d (no re-clip)\n", p[0], p[1], v); }
    glBitmap(-1, 1, 0, 0, 0, 0, pat); printf("   width -1: %s\n", en(err()));
    glRasterPos2f(-5, -5); glBitmap(1, 1, 0, 0, 3, 3, pat); rp(p); printf("   invalid raster pos: Bitmap moves? pos (%.9g, %.9g) err %s\n", p[0], p[1], en(err()));
    glBitmap(-1, 1, 0, 0, 0, 0, pat); printf("   invalid raster pos + width -1: %s\n", en(err()));
    /* 4. unpack state */
    clear_all(); glPixelStorei(GL_UNPACK_LSB_FIRST, 1); glRasterPos2i(2, 2); glBitmap(8, 3, 0, 0, 0, 0, pat);
    show("4a. LSB_FIRST=1, same 8x3 data:", 2, 2, 8, 3); reset_unpack();
    clear_all(); glRasterPos2i(2, 2); glBitmap(5, 4, 0, 0, 0, 0, pat);
    show("4b. 5x4, ALIGNMENT 4 (rows at bytes 0,4,8,12 = F0,AA,C3,56):", 2, 2, 5, 4);
    clear_all(); glPixelStorei(GL_UNPACK_ALIGNMENT, 2); glRasterPos2i(2, 2); glBitmap(5, 4, 0, 0, 0, 0, pat);
    show("4c. 5x4, ALIGNMENT 2 (rows F0,80,AA,FF):", 2, 2, 5, 4); reset_unpack();
    clear_all(); glPixelStorei(GL_UNPACK_ALIGNMENT, 1); glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3); glRasterPos2i(2, 2); glBitmap(8, 3, 0, 0, 0, 0, pat);
    show("4d. ALIGN 1, SKIP_PIXELS 3, 8x3 (row length = 8 bits -> 1 byte/row but bits span 2 bytes):", 2, 2, 8, 3);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0); glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    clear_all(); glRasterPos2i(2, 2); glBitmap(8, 3, 0, 0, 0, 0, pat);
    show("4e. ALIGN 1, SKIP_ROWS 2, 8x3 (rows 80,01,AA):", 2, 2, 8, 3);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0); glPixelStorei(GL_UNPACK_ROW_LENGTH, 16);
    clear_all(); glRasterPos2i(2, 2); glBitmap(8, 3, 0, 0, 0, 0, pat);
    show("4f. ALIGN 1, ROW_LENGTH 16, 8x3 (rows F0,80,AA):", 2, 2, 8, 3);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 12); glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2); glPixelStorei(GL_UNPACK_SKIP_ROWS, 1); glPixelStorei(GL_UNPACK_LSB_FIRST, 1);
    clear_all(); glRasterPos2i(2, 2); glBitmap(9, 3, 0, 0, 0, 0, pat);
    show("4g. ALIGN 1, ROW_LENGTH 12 (2 bytes/row), SKIP_PIXELS 2, SKIP_ROWS 1, LSB_FIRST, 9x3:", 2, 2, 9, 3);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    clear_all(); glRasterPos2i(2, 2); glBitmap(9, 2, 0, 0, 0, 0, pat);
    show("4h. ALIGN 8 (ROW_LENGTH 12 -> 2 bytes -> 8 bytes/row), SKIP_PIXELS 2, SKIP_ROWS 1, LSB_FIRST, 9x2:", 2, 2, 9, 2);
    reset_unpack(); glPixelStorei(GL_UNPACK_SWAP_BYTES, 1); glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    clear_all(); glRasterPos2i(2, 2); glBitmap(16, 2, 0, 0, 0, 0, pat);
    show("4i. SWAP_BYTES=1 (no effect expected), 16x2 rows F081, 8001:", 2, 2, 16, 2);
    reset_unpack(); glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    /* 5. fragment values: colour from raster colour, depth from raster z */
    clear_all(); glColor4f(0.2f, 0.4f, 0.6f, 0.8f); glRasterPos3f(20, 20, 0.3f); glColor4f(1, 0, 0, 1);
    glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80");
    { unsigned char c[4]; rd(20, 20, c); printf("5a. colour set before RasterPos (.2,.4,.6,.8), changed after: pixel %d %d %d %d\n", c[0], c[1], c[2], c[3]); }
    glEnable(GL_DEPTH_TEST); glDepthFunc(GL_ALWAYS);
    float zs[] = {0.3f, 0.5f, 0.25f, 1.0f / 3, 0.7f, 0.999999f, 0.0f, 1.0f, 0.123456f};
    for (unsigned i = 0; i < sizeof zs / sizeof zs[0]; i++) {
        /* ortho(-1,1): z_w = (1 - z_obj)/2 ... choose window z directly */
        glWindowPos3f(20, 20, zs[i]); rp(p);
        glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80");
        GLuint z = rdz(20, 20);
        double zw = p[2];
        printf("5b. raster z %.9g -> depth 0x%06x (z*16777215=%.4f; rne %u; via (z*2-1)*0.5+0.5 f32: %.9g)\n", p[2], z, zw * 16777215.0,
               (unsigned)lrint(zw * 16777215.0), (float)((p[2] * 2.0f - 1.0f) * 0.5f + 0.5f));
    }
    {   /* random raster z sweep: bitmap and colour DrawPixels fragments */
        srand(3); static float zr[2][2000]; int n = 0;
        for (int op = 0; op < 2; op++) {
            clear_all(); glEnable(GL_DEPTH_TEST); glDepthFunc(GL_ALWAYS);
            for (int i = 0; i < 48 * 40; i++) {
                float z = (float)rand() / (float)RAND_MAX; if (i % 4 == 0) z *= 0.01f; zr[op][i] = z;
                glWindowPos3f((float)(i % 48), (float)(i / 48), z);
                if (op == 0) glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80"); else { GLubyte px[4] = {1, 2, 3, 4}; glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); }
            }
            static GLuint zb[48 * 40]; glPixelStorei(GL_PACK_ALIGNMENT, 4); glReadPixels(0, 0, 48, 40, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, zb);
            int mA = 0, mB = 0; n = 48 * 40;
            for (int i = 0; i < n; i++) { float z = zr[op][i]; GLuint got = zb[i] >> 8;
                mA += got == (GLuint)lrintf(z * 16777215.0f);
                float zz = fmaf(z * 2.0f - 1.0f, 0.5f, 0.5f); mB += got == (GLuint)lrintf(zz * 16777215.0f); }
            printf("5b'. %s at %d random raster z: stored == rne(f32(z*16777215)) %d, == rne(f32(fma(z*2-1,.5,.5)*16777215)) %d\n", op ? "DrawPixels" : "Bitmap", n, mA, mB);
        }
    }
    glDepthFunc(GL_LESS);
    clear_all(); glWindowPos3f(20, 20, 0.5f); glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80");
    glWindowPos3f(21, 20, 0.5f); glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80");
    glColor3f(0, 1, 0); glWindowPos3f(20, 20, 0.6f); glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80");
    glWindowPos3f(21, 20, 0.4f); glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80");
    printf("5c. depth LESS: z .5 red then z .6 green at (20,20) -> %08x ; then z .4 green at (21,20) -> %08x\n", rd32(20, 20), rd32(21, 20));
    glDisable(GL_DEPTH_TEST);
    /* texture: what texcoord do bitmap fragments use? */
    {
        GLubyte tex[4 * 4] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255}; /* 2x2: R G / B Y */
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST); glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        glEnable(GL_TEXTURE_2D);
        clear_all(); glColor3f(1, 1, 1); glTexCoord2f(0.75f, 0.75f); /* raster texcoord -> texel (1,1) = yellow */
        glWindowPos2i(4, 4); static const GLubyte ones[8] = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
        glBitmap(8, 8, 0, 0, 0, 0, ones);
        glFinish();
        printf("5d. TEXTURE_2D REPLACE, 2x2 tex R G / B Y, raster texcoord (.75,.75) [texel Y]; bitmap 8x8 at (4,4) (cached 512x32 quad):\n");
        for (int y = 11; y >= 4; y--) { printf("   "); for (int x = 4; x < 12; x++) { unsigned c = rd32(x, y); putchar(c == 0xff0000ff ? 'R' : c == 0xff00ff00 ? 'G' : c == 0xffff0000 ? 'B' : c == 0xff00ffff ? 'Y' : '?'); } putchar('\n'); }
        clear_all(); glWindowPos2i(4, 4); { static GLubyte big[40 * 8]; memset(big, 0xff, sizeof big); glBitmap(8, 40, 0, 0, 0, 0, big); }
        printf("   uncached (8x40 > 32 rows) bitmap at (4,4), rows 4..43 col 4: ");
        for (int y = 4; y < 44; y += 1) { unsigned c = rd32(4, y); putchar(c == 0xff0000ff ? 'R' : c == 0xff00ff00 ? 'G' : c == 0xffff0000 ? 'B' : c == 0xff00ffff ? 'Y' : '?'); } putchar('\n');
        glDisable(GL_TEXTURE_2D); glTexCoord4f(0, 0, 0, 1);
    }
    /* fog */
    {
        clear_all(); glEnable(GL_FOG); glFogi(GL_FOG_MODE, GL_LINEAR); glFogf(GL_FOG_START, 0); glFogf(GL_FOG_END, 10);
        GLfloat fc[4] = {0, 0, 1, 1}; glFogfv(GL_FOG_COLOR, fc);
        glColor3f(1, 0, 0); glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glRasterPos3f(20, 20, -0.0f);
        glGetFloatv(GL_CURRENT_RASTER_DISTANCE, p);
        glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80"); unsigned char c[4]; rd(20, 20, c);
        printf("5e. FOG LINEAR 0..10, red, raster distance %.4f: bitmap pixel %d %d %d %d\n", p[0], c[0], c[1], c[2], c[3]);
        glDisable(GL_FOG);
    }
    /* alpha test, blend, stencil, scissor, logic op, color mask */
    {
        clear_all(); glColor4f(1, 1, 1, 0.25f); glWindowPos2i(30, 30); glEnable(GL_ALPHA_TEST); glAlphaFunc(GL_GREATER, 0.5f);
        glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80"); glDisable(GL_ALPHA_TEST);
        printf("5f. alpha test GREATER .5 with alpha .25: %08x\n", rd32(30, 30));
        clear_all(); glClearColor(0, 0, 1, 1); glClear(GL_COLOR_BUFFER_BIT); glClearColor(0, 0, 0, 0);
        glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA); glColor4f(1, 0, 0, 0.25f); glWindowPos2i(30, 30);
        glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80"); glDisable(GL_BLEND);
        printf("5g. blend SRC_ALPHA over blue, red a=.25: %08x\n", rd32(30, 30));
        clear_all(); glEnable(GL_STENCIL_TEST); glStencilFunc(GL_ALWAYS, 5, 0xff); glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
        glColor3f(1, 1, 1); glWindowPos2i(30, 30); glBitmap(2, 1, 0, 0, 0, 0, (const GLubyte *)"\x80");
        printf("5h. stencil REPLACE 5: stencil at (30,30)=%d (31,30)=%d (bit clear)\n", rds(30, 30), rds(31, 30));
        glDisable(GL_STENCIL_TEST);
        clear_all(); glEnable(GL_SCISSOR_TEST); glScissor(31, 0, 64, 64); glWindowPos2i(30, 30); glBitmap(2, 1, 0, 0, 0, 0, (const GLubyte *)"\xC0");
        printf("5i. scissor x>=31, bitmap 2 px at 30,31: %08x %08x\n", rd32(30, 30), rd32(31, 30)); glDisable(GL_SCISSOR_TEST);
        clear_all(); glColorMask(1, 0, 1, 1); glWindowPos2i(30, 30); glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80"); glColorMask(1, 1, 1, 1);
        printf("5j. colormask (1,0,1,1), white: %08x\n", rd32(30, 30));
        clear_all(); glWindowPos2i(-3, -2); glBitmap(8, 3, 0, 0, 0, 0, pat); glWindowPos2i(60, 46); glBitmap(8, 3, 0, 0, 0, 0, pat);
        printf("5k. partly outside window: bitmap at (-3,-2) and (60,46):\n"); dump_rect(0, 0, 6, 2, 0); dump_rect(58, 45, 6, 3, 0);
    }
    /* 6. bitmap cache: later state applies to earlier cached bitmaps */
    {
        clear_all(); glClearColor(0, 0, 1, 1); glClear(GL_COLOR_BUFFER_BIT); glClearColor(0, 0, 0, 0);
        glColor4f(1, 0, 0, 0.5f); glWindowPos2i(10, 10); glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80");
        glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glWindowPos2i(12, 10); glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80");
        glDisable(GL_BLEND); glFinish();
        printf("6a. red a=.5 bitmap (blend off) at (10,10); enable blend; bitmap at (12,10); -> (10,10)=%08x (12,10)=%08x\n", rd32(10, 10), rd32(12, 10));
        clear_all(); glClearColor(0, 0, 1, 1); glClear(GL_COLOR_BUFFER_BIT); glClearColor(0, 0, 0, 0);
        glWindowPos2i(10, 10); glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80");
        glEnable(GL_BLEND); glFinish(); glDisable(GL_BLEND);
        printf("6b. bitmap (blend off), enable blend, glFinish (flush, no revalidation): (10,10)=%08x\n", rd32(10, 10));
        clear_all(); glClearColor(0, 0, 1, 1); glClear(GL_COLOR_BUFFER_BIT); glClearColor(0, 0, 0, 0);
        glWindowPos2i(10, 10); glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80");
        glEnable(GL_BLEND); glColor4f(0, 1, 0, 0.5f); glWindowPos2i(12, 10); glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80");
        glDisable(GL_BLEND); glFinish();
        printf("6c. red bitmap (blend off), enable blend, GREEN bitmap (colour change flushes): (10,10)=%08x (12,10)=%08x\n", rd32(10, 10), rd32(12, 10));
        clear_all(); glClearColor(0, 0, 1, 1); glClear(GL_COLOR_BUFFER_BIT); glClearColor(0, 0, 0, 0);
        glColor4f(1, 0, 0, 0.5f); glWindowPos2i(10, 10); glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80");
        glEnable(GL_BLEND); glWindowPos2i(10, 50); glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80"); /* outside cache rows -> flush */
        glDisable(GL_BLEND); glFinish();
        printf("6d. same but 2nd bitmap 40 rows away (cache flush before accumulating): (10,10)=%08x\n", rd32(10, 10));
        /* depth: z within 1e-6 shares the first bitmap's z */
        clear_all(); glEnable(GL_DEPTH_TEST); glDepthFunc(GL_ALWAYS);
        glWindowPos3f(10, 10, 0.5f); glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80");
        glWindowPos3f(12, 10, 0.5000009f); glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80");
        glWindowPos3f(14, 10, 0.500002f); glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80");
        printf("6e. z .5, then .5000009 (|dz|<=1e-6: cached with z .5), then .500002: depths %06x %06x %06x (.5000009*(2^24-1)=%.1f)\n",
               rdz(10, 10), rdz(12, 10), rdz(14, 10), 0.5000009 * 16777215);
        glDepthFunc(GL_LESS); glDisable(GL_DEPTH_TEST);
        /* depth func change between cached bitmaps */
        clear_all(); glEnable(GL_DEPTH_TEST); glDepthFunc(GL_ALWAYS); glColor3f(0, 0, 1);
        glWindowPos3f(0, 0, 0.5f); { static GLubyte f[64]; memset(f, 0xff, 64); glBitmap(32, 16, 0, 0, 0, 0, f); } glFinish();
        glColor3f(1, 0, 0); glDepthFunc(GL_LESS); glWindowPos3f(10, 10, 0.7f); glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80");
        glDepthFunc(GL_GREATER); glWindowPos3f(12, 10, 0.7f); glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80");
        glFinish();
        printf("6f. depth .5 everywhere; red z=.7 with LESS at (10,10) [should fail], then GREATER at (12,10): (10,10)=%08x (12,10)=%08x\n", rd32(10, 10), rd32(12, 10));
        glDisable(GL_DEPTH_TEST); glDepthFunc(GL_LESS);
    }
    /* 7. display list: bitmap captured at compile time */
    {
        GLubyte b[1] = {0x80}; GLuint l = glGenLists(1);
        glPixelStorei(GL_UNPACK_LSB_FIRST, 0);
        glNewList(l, GL_COMPILE); glBitmap(1, 1, 0, 0, 2, 0, b); glEndList();
        b[0] = 0x00; glPixelStorei(GL_UNPACK_LSB_FIRST, 1);
        clear_all(); glColor3f(1, 1, 1); glWindowPos2i(5, 5); glCallList(l); glCallList(l); rp(p);
        printf("7. display list Bitmap compiled with data 0x80 (then data zeroed, LSB_FIRST set): (5,5)=%08x (7,5)=%08x rp.x after 2 calls=%.7g\n", rd32(5, 5), rd32(7, 5), p[0]);
        reset_unpack();
    }
    ctx_close();
    return 0;
}
