/* run: gcc -O1 -ffp-contract=off -o p_readpix p_readpix.c -lOSMesa -lGL -lm && LP_NUM_THREADS=0 ./p_readpix > p_readpix.out 2>&1
 * glReadPixels from RGBA8 / Z24S8: every GL 1.5 format x type vs conversion models, pack state,
 * out-of-window reads, depth/stencil types, errors, RGB (no alpha) buffer. */
#include "pp.h"
#include "fmt.h"
#define W 64
#define H 32
static uint64_t umax(int n) { return n >= 64 ? ~0ull : (1ull << n) - 1; }
static uint64_t unorm_to_unorm(uint64_t x, int sb, int db) {
    if (sb < db) { uint64_t r = 0; int have = 0; while (have < db) { r = (r << sb) | x; have += sb; } return r >> (have - db); }
    if (sb > db) return (x * umax(db) + umax(sb) / 2) / umax(sb);
    return x;
}
/* model: value written for one component, given 8-bit framebuffer value x (or float L for luminance) */
static double comp_model(GLenum t, int bits, int isfloat_src, unsigned x, float L, int packed_mode) {
    if (isfloat_src) { /* from float (luminance path): _mesa_float_to_unorm/snorm */
        switch (t) {
        case GL_UNSIGNED_BYTE: return (double)lrintf(L * 255.0f);
        case GL_BYTE: return (double)lrintf(L * 127.0f);
        case GL_UNSIGNED_SHORT: return (double)lrintf(L * 65535.0f);
        case GL_SHORT: return (double)lrintf(L * 32767.0f);
        case GL_UNSIGNED_INT: return (double)(uint32_t)(int64_t)rintf(L * 4294967295.0f); /* float product, wraps at L = 1 */
        case GL_INT: return (double)(int32_t)(int64_t)rintf(L * 2147483647.0f);
        case GL_FLOAT: return L;
        }
    }
    switch (t) {
    case GL_UNSIGNED_BYTE: return x;
    case GL_BYTE: return (double)unorm_to_unorm(x, 8, 7);
    case GL_UNSIGNED_SHORT: return (double)unorm_to_unorm(x, 8, 16);
    case GL_SHORT: return (double)unorm_to_unorm(x, 8, 15);
    case GL_UNSIGNED_INT: return (double)unorm_to_unorm(x, 8, 32);
    case GL_INT: return (double)unorm_to_unorm(x, 8, 31);
    case GL_FLOAT: return (float)x * (1.0f / 255.0f);
    }
    /* packed component of `bits` bits */
    if (packed_mode == 0) return (double)lrintf((float)x * (1.0f / 255.0f) * (float)umax(bits));
    if (packed_mode == 1) return (double)unorm_to_unorm(x, 8, bits);
    return (double)(x >> (8 - bits));
}
static double read_comp(GLenum t, const unsigned char *p, int i) {
    switch (t) {
    case GL_UNSIGNED_BYTE: return p[i]; case GL_BYTE: return (int8_t)p[i];
    case GL_UNSIGNED_SHORT: return ((uint16_t *)p)[i]; case GL_SHORT: return ((int16_t *)p)[i];
    case GL_UNSIGNED_INT: return ((uint32_t *)p)[i]; case GL_INT: return ((int32_t *)p)[i];
    case GL_FLOAT: return ((float *)p)[i];
    }
    return 0;
}
int main(void) {
    ctx_open(W, H);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1); glPixelStorei(GL_PACK_ALIGNMENT, 1);
    static unsigned char fbimg[W * H * 4];
    srand(8);
    for (int i = 0; i < W * H * 4; i++) fbimg[i] = rand();
    for (int i = 0; i < 256; i++) fbimg[i * 4] = i, fbimg[i * 4 + 1] = 255 - i, fbimg[i * 4 + 2] = i ^ 0x55, fbimg[i * 4 + 3] = i;
    glWindowPos2i(0, 0); glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, fbimg);
    static unsigned char buf[W * H * 16];
    printf("A. colour formats x types (framebuffer: random RGBA8), components matching the model\n");
    for (int fi = 0; fi < NFORMATS; fi++) for (int ti = 0; ti < NTYPES; ti++) {
        GLenum f = FORMATS[fi].e, t = TYPES[ti].e;
        if (!valid_combo(f, t)) continue;
        memset(buf, 0xAB, sizeof buf);
        glReadPixels(0, 0, W, H, f, t, buf);
        GLenum e = err();
        int pb = pixel_bytes(f, t), n = ncomp(f);
        int b, bits[4], rev, np = packed_info(t, &b, bits, &rev);
        long ok[3] = {0, 0, 0}, tot = 0; char first[160] = "";
        for (int p = 0; p < W * H; p++) {
            const unsigned char *px = fbimg + p * 4;
            float R = px[0] * (1.0f / 255.0f), G = px[1] * (1.0f / 255.0f), B = px[2] * (1.0f / 255.0f);
            float L = R + G + B; if (L > 1) L = 1;
            Comp c[4];
            for (int i = 0; i < n; i++) {
                int d = comp_dest(f, i);
                double got;
                if (np) { decode(f, t, buf + p * pb, c); got = c[i].raw; }
                else got = read_comp(t, buf + p * pb, i);
                for (int m = 0; m < (np ? 3 : 1); m++) {
                    int lum = f == GL_LUMINANCE || f == GL_LUMINANCE_ALPHA; /* whole conversion through RGBA float */
                    double want = d == 4 ? comp_model(t, 0, 1, 0, L, 0) : lum ? comp_model(t, 0, 1, 0, px[d] * (1.0f / 255.0f), 0) : comp_model(t, np ? bits[i] : 0, 0, px[d], 0, m);
                    int eq = t == GL_FLOAT ? fbits((float)got) == fbits((float)want) : got == want;
                    ok[m] += eq;
                    if (!eq && m == (np ? 1 : 0) && !first[0]) snprintf(first, sizeof first, "px%d comp%d fb=%d got %.10g want %.10g", p, i, d == 4 ? -1 : px[d], got, want);
                }
                tot++;
            }
        }
        if (np) printf("  %-16s %-28s %s float-rne %ld/%ld, int-rounded %ld, shift %ld  %s\n", FORMATS[fi].n, TYPES[ti].n, en(e), ok[0], tot, ok[1], ok[2], first);
        else printf("  %-16s %-28s %s %ld/%ld  %s\n", FORMATS[fi].n, TYPES[ti].n, en(e), ok[0], tot, first);
    }
    /* B. pack state */
    printf("B. pack state (buffer pre-filled 0xAB; region 3x2 at (5,4), GL_RGB/UNSIGNED_BYTE)\n");
    {
        struct { int rl, sp, sr, al, swap; } cs[] = {{0, 0, 0, 1, 0}, {0, 0, 0, 4, 0}, {0, 0, 0, 8, 0}, {7, 0, 0, 1, 0}, {7, 2, 1, 2, 0}, {5, 1, 2, 4, 0}};
        for (unsigned k = 0; k < sizeof cs / sizeof cs[0]; k++) {
            glPixelStorei(GL_PACK_ROW_LENGTH, cs[k].rl); glPixelStorei(GL_PACK_SKIP_PIXELS, cs[k].sp); glPixelStorei(GL_PACK_SKIP_ROWS, cs[k].sr); glPixelStorei(GL_PACK_ALIGNMENT, cs[k].al);
            memset(buf, 0xAB, 256); glReadPixels(5, 4, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, buf);
            int last = 255; while (last >= 0 && buf[last] == 0xAB) last--;
            int rowlen = cs[k].rl ? cs[k].rl : 3, rowbytes = rowlen * 3, stride = (rowbytes + cs[k].al - 1) / cs[k].al * cs[k].al;
            int ok = 1;
            for (int r = 0; r < 2; r++) for (int c = 0; c < 3; c++) for (int q = 0; q < 3; q++) {
                int off = (cs[k].sr + r) * stride + (cs[k].sp + c) * 3 + q;
                if (buf[off] != fbimg[((4 + r) * W + 5 + c) * 4 + q]) ok = 0;
            }
            int written = 0; for (int i = 0; i < 256; i++) written += buf[i] != 0xAB;
            printf("  ROW_LENGTH %d SKIP_PIXELS %d SKIP_ROWS %d ALIGNMENT %d: values at spec offsets %s, stride %d, last byte written %d, bytes changed %d (expected %d)\n",
                   cs[k].rl, cs[k].sp, cs[k].sr, cs[k].al, ok ? "OK" : "WRONG", stride, last, written, 18);
        }
        glPixelStorei(GL_PACK_ROW_LENGTH, 0); glPixelStorei(GL_PACK_SKIP_PIXELS, 0); glPixelStorei(GL_PACK_SKIP_ROWS, 0); glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glPixelStorei(GL_PACK_IMAGE_HEIGHT, 5); glPixelStorei(GL_PACK_SKIP_IMAGES, 3);
        memset(buf, 0xAB, 256); glReadPixels(5, 4, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, buf);
        printf("  PACK_IMAGE_HEIGHT 5 / SKIP_IMAGES 3: first byte %s (ignored for 2D: %s)\n", buf[0] == fbimg[(4 * W + 5) * 4] ? "at offset 0" : "moved", buf[0] == fbimg[(4 * W + 5) * 4] ? "yes" : "no");
        glPixelStorei(GL_PACK_IMAGE_HEIGHT, 0); glPixelStorei(GL_PACK_SKIP_IMAGES, 0);
        glPixelStorei(GL_PACK_SWAP_BYTES, 1);
        uint16_t us[4]; uint32_t ui[4]; float fl[4];
        glReadPixels(0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT, us); glReadPixels(0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_INT, ui); glReadPixels(0, 1, 1, 1, GL_RGBA, GL_FLOAT, fl);
        uint16_t p565; glReadPixels(0, 1, 1, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &p565);
        unsigned char *px = fbimg + W * 4;
        printf("  SWAP_BYTES: fb R=%d: ushort %04x (unswapped %04x), uint %08x, float bits %08x (unswapped %08x), 5_6_5 %04x\n", px[0], us[0], px[0] * 257, ui[0], fbits(fl[0]), fbits(px[0] * (1.0f / 255.0f)), p565);
        glPixelStorei(GL_PACK_SWAP_BYTES, 0);
        glReadPixels(0, 1, 1, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &p565); printf("  (5_6_5 unswapped %04x)\n", p565);
    }
    /* C. out of window */
    {
        memset(buf, 0xAB, sizeof buf);
        glReadPixels(-2, -1, 4, 3, GL_RGBA, GL_UNSIGNED_BYTE, buf);
        printf("C. ReadPixels(-2,-1,4,3) RGBA/UB: err %s; per pixel: ", en(err()));
        for (int r = 0; r < 3; r++) for (int c = 0; c < 4; c++) { unsigned char *p = buf + (r * 4 + c) * 4; int x = c - 2, y = r - 1;
            int inside = x >= 0 && y >= 0; int ok = inside ? !memcmp(p, fbimg + (y * W + x) * 4, 4) : (p[0] == 0xAB && p[1] == 0xAB && p[2] == 0xAB && p[3] == 0xAB);
            printf("%c", !ok ? '!' : inside ? 'v' : '-'); }
        printf("  (v = framebuffer value, - = untouched 0xAB, ! = other)\n");
        memset(buf, 0xAB, 64); glReadPixels(W - 1, H - 1, 3, 1, GL_RGBA, GL_UNSIGNED_BYTE, buf);
        printf("   ReadPixels(W-1,H-1,3,1): pixel0 %s, pixel1 %02x, pixel2 %02x\n", !memcmp(buf, fbimg + ((H - 1) * W + W - 1) * 4, 4) ? "fb" : "?", buf[4], buf[8]);
        memset(buf, 0xAB, 64); glReadPixels(W + 5, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, buf); printf("   fully outside: err %s first byte %02x\n", en(err()), buf[0]);
    }
    /* D. depth and stencil types */
    {
        float zv[4] = {0.0f, 0.3f, 0.5f, 1.0f}; GLubyte sv[4] = {0, 1, 0x81, 0xff};
        glEnable(GL_DEPTH_TEST); glDepthFunc(GL_ALWAYS); glWindowPos2i(0, 0); glDrawPixels(4, 1, GL_DEPTH_COMPONENT, GL_FLOAT, zv); glDisable(GL_DEPTH_TEST);
        glWindowPos2i(0, 0); glDrawPixels(4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sv);
        GLuint zu[4]; glReadPixels(0, 0, 4, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, zu);
        printf("D. depth {0,.3,.5,1} (Z24 %06x %06x %06x %06x):\n", zu[0] >> 8, zu[1] >> 8, zu[2] >> 8, zu[3] >> 8);
        GLenum ty[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT};
        const char *tn[] = {"UNSIGNED_BYTE", "BYTE", "UNSIGNED_SHORT", "SHORT", "UNSIGNED_INT", "INT", "FLOAT"};
        for (int i = 0; i < 7; i++) {
            memset(buf, 0, 64); glReadPixels(0, 0, 4, 1, GL_DEPTH_COMPONENT, ty[i], buf); GLenum e = err();
            printf("   DEPTH %-15s %s:", tn[i], en(e)); for (int k = 0; k < 4; k++) printf(" %.10g", read_comp(ty[i], buf, k));
            if (ty[i] == GL_FLOAT) { float *f = (float *)buf; printf("  [bits %08x; z24/16777215 f32 %08x, f64->f32 %08x]", fbits(f[1]), fbits((float)(zu[1] >> 8) * (1.0f / 16777215.0f)), fbits((float)((double)(zu[1] >> 8) / 16777215.0))); }
            printf("\n");
        }
        for (int i = 0; i < 7; i++) {
            memset(buf, 0, 64); glReadPixels(0, 0, 4, 1, GL_STENCIL_INDEX, ty[i], buf); GLenum e = err();
            printf("   STENCIL {0,1,0x81,0xff} %-15s %s:", tn[i], en(e)); for (int k = 0; k < 4; k++) printf(" %.10g", read_comp(ty[i], buf, k)); printf("\n");
        }
    }
    /* E. errors */
    {
        err();
        struct { GLenum f, t; int w; const char *n; } es[] = {
            {0x1234, GL_UNSIGNED_BYTE, 1, "bogus format, UB"}, {GL_RGBA, 0x1234, 1, "RGBA, bogus type"}, {0x1234, 0x1234, 1, "bogus, bogus"},
            {GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, 1, "RGBA, 5_6_5"}, {GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, 1, "RGB, 4_4_4_4"}, {0x1234, GL_UNSIGNED_SHORT_5_6_5, 1, "bogus, 5_6_5"},
            {GL_RGBA, GL_BITMAP, 1, "RGBA, BITMAP"}, {GL_LUMINANCE, GL_FLOAT, 1, "LUMINANCE, FLOAT"}, {GL_LUMINANCE_ALPHA, GL_FLOAT, 1, "LUMINANCE_ALPHA, FLOAT"},
            {GL_COLOR_INDEX, GL_UNSIGNED_BYTE, 1, "COLOR_INDEX, UB"}, {GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT_5_6_5, 1, "DEPTH, 5_6_5"}, {GL_DEPTH_COMPONENT, GL_BITMAP, 1, "DEPTH, BITMAP"},
            {GL_RGBA, GL_UNSIGNED_BYTE, -1, "width -1"}, {0x1234, 0x1234, -1, "width -1 + bogus enums"}, {GL_STENCIL_INDEX, GL_FLOAT, 1, "STENCIL, FLOAT"},
            {GL_INTENSITY, GL_UNSIGNED_BYTE, 1, "INTENSITY, UB"}, {GL_RG, GL_UNSIGNED_BYTE, 1, "RG, UB"}, {GL_RGBA_INTEGER, GL_UNSIGNED_BYTE, 1, "RGBA_INTEGER, UB"},
            {GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, 1, "DEPTH_STENCIL, 24_8"}, {GL_RGBA, GL_HALF_FLOAT, 1, "RGBA, HALF_FLOAT"}, {GL_ABGR_EXT, GL_UNSIGNED_BYTE, 1, "ABGR_EXT, UB"}};
        printf("E. glReadPixels errors:\n");
        for (unsigned k = 0; k < sizeof es / sizeof es[0]; k++) { glReadPixels(0, 0, es[k].w, 1, es[k].f, es[k].t, buf); printf("   %-28s -> %s\n", es[k].n, en(err())); }
        glBegin(GL_POINTS); glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, buf); glEnd(); printf("   inside Begin/End -> %s\n", en(err()));
        printf("   glDrawPixels errors:\n");
        for (unsigned k = 0; k < sizeof es / sizeof es[0]; k++) { glWindowPos2i(0, 0); memset(buf, 0, 64); glDrawPixels(es[k].w, 1, es[k].f, es[k].t, buf); printf("   %-28s -> %s\n", es[k].n, en(err())); }
        glRasterPos2f(-5, -5); glDrawPixels(1, 1, 0x1234, GL_UNSIGNED_BYTE, buf); printf("   DrawPixels bogus format with INVALID raster pos -> %s\n", en(err()));
        glDrawPixels(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, buf); printf("   DrawPixels width -1 with invalid raster pos -> %s\n", en(err()));
        glCopyPixels(0, 0, 1, 1, 0x1234); printf("   CopyPixels bogus type -> %s; ", en(err()));
        glCopyPixels(0, 0, -1, 1, GL_COLOR); printf("width -1 -> %s; ", en(err()));
        glWindowPos2i(0, 0); glCopyPixels(0, 0, 1, 1, GL_DEPTH_STENCIL); printf("DEPTH_STENCIL -> %s\n", en(err()));
    }
    ctx_close();
    /* F. contexts without depth/stencil, RGB (no alpha) */
    {
        OSMesaContext c2 = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL); unsigned char *b2 = calloc(16 * 16, 4);
        OSMesaMakeCurrent(c2, b2, GL_UNSIGNED_BYTE, 16, 16);
        float z; glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z); printf("F. no depth buffer: ReadPixels DEPTH -> %s; ", en(err()));
        GLubyte s; glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s); printf("STENCIL -> %s; ", en(err()));
        glWindowPos2i(0, 0); glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z); printf("DrawPixels DEPTH -> %s; ", en(err()));
        glCopyPixels(0, 0, 1, 1, GL_DEPTH); printf("CopyPixels DEPTH -> %s; ", en(err()));
        glDrawPixels(1, 1, GL_DEPTH_COMPONENT, 0x1234, &z); printf("DrawPixels DEPTH+bogus type -> %s\n", en(err()));
        OSMesaDestroyContext(c2); free(b2);
        OSMesaContext c3 = OSMesaCreateContextExt(OSMESA_RGB, 24, 8, 0, NULL); unsigned char *b3 = calloc(16 * 16, 3);
        OSMesaMakeCurrent(c3, b3, GL_UNSIGNED_BYTE, 16, 16);
        GLint ab; glGetIntegerv(GL_ALPHA_BITS, &ab);
        glClearColor(0.2f, 0.4f, 0.6f, 0.8f); glClear(GL_COLOR_BUFFER_BIT);
        unsigned char p4[4]; float f4[4]; glReadPixels(3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p4); glReadPixels(3, 3, 1, 1, GL_RGBA, GL_FLOAT, f4);
        unsigned char a1; glReadPixels(3, 3, 1, 1, GL_ALPHA, GL_UNSIGNED_BYTE, &a1);
        printf("   OSMESA_RGB context: ALPHA_BITS %d; clear (.2,.4,.6,.8) -> RGBA/UB %d %d %d %d, FLOAT alpha %g, ALPHA/UB %d\n", ab, p4[0], p4[1], p4[2], p4[3], f4[3], a1);
        OSMesaDestroyContext(c3); free(b3);
    }
    return 0;
}
