/* probe_mipgen_dump.c - the levels GL_GENERATE_MIPMAP stores on llvmpipe, dumped texel by texel for
 * crates/raster/tests/texture_mipmap.rs. Level 0 is uploaded as GL_RGBA/GL_UNSIGNED_BYTE from the
 * pseudo-random bytes printed on the "in" lines; every level is read back with glGetTexImage in a
 * format/type that returns the stored channel values exactly.
 * Lines: "case <name> <target> <ifmt> <w> <h> <d>", "in <face> <r g b a> ..." (level 0 input, per texel),
 *        "lv <level> <face> <c0 c1 c2 c3> ..." (stored values per texel, storage channel order R,G,B,A / L / ...)
 * build: cc -O1 -o probe_mipgen_dump probe_mipgen_dump.c -lOSMesa -lGL
 * run:   LP_NUM_THREADS=0 ./probe_mipgen_dump > probe_mipgen_dump.out */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static unsigned rs = 4242;
static unsigned rnd(void) { rs = rs * 1103515245u + 12345u; return (rs >> 8) & 0xffffff; }

struct fmt { GLenum ifmt, rfmt, rtype; int nch; };
static void run(const char *name, GLenum target, struct fmt F, int w, int h, int d)
{
    static unsigned char img[6][64 * 64 * 4];
    int nf = target == GL_TEXTURE_CUBE_MAP ? 6 : 1;
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(target, t);
    glTexParameteri(target, GL_GENERATE_MIPMAP, GL_TRUE);
    printf("case %s 0x%04x 0x%04x %d %d %d\n", name, target, F.ifmt, w, h, d);
    for (int f = 0; f < nf; f++) {
        for (int i = 0; i < w * h * d * 4; i++) img[f][i] = (unsigned char)(rnd() & 255);
        printf("in %d", f);
        for (int i = 0; i < w * h * d * 4; i++) printf(" %u", img[f][i]);
        printf("\n");
        if (target == GL_TEXTURE_1D) glTexImage1D(target, 0, F.ifmt, w, 0, GL_RGBA, GL_UNSIGNED_BYTE, img[f]);
        else if (target == GL_TEXTURE_3D) glTexImage3D(target, 0, F.ifmt, w, h, d, 0, GL_RGBA, GL_UNSIGNED_BYTE, img[f]);
        else if (target == GL_TEXTURE_CUBE_MAP)
            glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, F.ifmt, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, img[f]);
        else glTexImage2D(target, 0, F.ifmt, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, img[f]);
    }
    for (int l = 1; l < 16; l++) {
        GLint lw = 0, lh = 0, ld = 0;
        GLenum qt = target == GL_TEXTURE_CUBE_MAP ? GL_TEXTURE_CUBE_MAP_POSITIVE_X : target;
        glGetTexLevelParameteriv(qt, l, GL_TEXTURE_WIDTH, &lw);
        glGetTexLevelParameteriv(qt, l, GL_TEXTURE_HEIGHT, &lh);
        glGetTexLevelParameteriv(qt, l, GL_TEXTURE_DEPTH, &ld);
        if (!lw) break;
        for (int f = 0; f < nf; f++) {
            static unsigned char buf[64 * 64 * 64 * 8];
            GLenum ft = target == GL_TEXTURE_CUBE_MAP ? GL_TEXTURE_CUBE_MAP_POSITIVE_X + f : target;
            glGetTexImage(ft, l, F.rfmt, F.rtype, buf);
            printf("lv %d %d", l, f);
            int n = lw * lh * ld;
            for (int i = 0; i < n; i++) {
                unsigned c[4] = { 0, 0, 0, 0 };
                if (F.rtype == GL_UNSIGNED_BYTE) for (int k = 0; k < F.nch; k++) c[k] = buf[i * F.nch + k];
                else if (F.rtype == GL_UNSIGNED_SHORT) for (int k = 0; k < F.nch; k++) c[k] = ((unsigned short *)buf)[i * F.nch + k];
                else if (F.rtype == GL_UNSIGNED_SHORT_4_4_4_4) { unsigned v = ((unsigned short *)buf)[i]; c[0] = v >> 12; c[1] = (v >> 8) & 15; c[2] = (v >> 4) & 15; c[3] = v & 15; }
                else if (F.rtype == GL_UNSIGNED_SHORT_5_5_5_1) { unsigned v = ((unsigned short *)buf)[i]; c[0] = v >> 11; c[1] = (v >> 6) & 31; c[2] = (v >> 1) & 31; c[3] = v & 1; }
                else if (F.rtype == GL_UNSIGNED_BYTE_3_3_2) { unsigned v = buf[i]; c[0] = v >> 5; c[1] = (v >> 2) & 7; c[2] = v & 3; }
                else if (F.rtype == GL_UNSIGNED_SHORT_5_6_5) { unsigned v = ((unsigned short *)buf)[i]; c[0] = v >> 11; c[1] = (v >> 5) & 63; c[2] = v & 31; }
                else if (F.rtype == GL_UNSIGNED_INT_2_10_10_10_REV) { unsigned v = ((unsigned *)buf)[i]; c[0] = v & 1023; c[1] = (v >> 10) & 1023; c[2] = (v >> 20) & 1023; c[3] = v >> 30; }
                printf(" %u %u %u %u", c[0], c[1], c[2], c[3]);
            }
            printf("\n");
        }
    }
    glDeleteTextures(1, &t);
}

int main(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    void *b = calloc(64 * 64, 4);
    OSMesaMakeCurrent(c, b, GL_UNSIGNED_BYTE, 64, 64);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    struct fmt rgba8 = { GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, 4 }, rgb8 = { GL_RGB8, GL_RGB, GL_UNSIGNED_BYTE, 3 };
    struct fmt l8 = { GL_LUMINANCE8, GL_LUMINANCE, GL_UNSIGNED_BYTE, 1 }, la8 = { GL_LUMINANCE8_ALPHA8, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, 2 };
    struct fmt rgba4 = { GL_RGBA4, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, 4 }, rgb5a1 = { GL_RGB5_A1, GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, 4 };
    struct fmt rgb5 = { GL_RGB5, GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, 3 };
    struct fmt rgba16 = { GL_RGBA16, GL_RGBA, GL_UNSIGNED_SHORT, 4 }, l16 = { GL_LUMINANCE16, GL_LUMINANCE, GL_UNSIGNED_SHORT, 1 };
    struct fmt rgb10a2 = { GL_RGB10_A2, GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, 4 };
    struct fmt a8 = { GL_ALPHA8, GL_ALPHA, GL_UNSIGNED_BYTE, 1 }, i8 = { GL_INTENSITY8, GL_LUMINANCE, GL_UNSIGNED_BYTE, 1 };
    run("2d-rgba8", GL_TEXTURE_2D, rgba8, 16, 16, 1);
    run("2d-rgba8-npot", GL_TEXTURE_2D, rgba8, 13, 7, 1);
    run("2d-rgba8-32x8", GL_TEXTURE_2D, rgba8, 32, 8, 1);
    run("2d-rgb8", GL_TEXTURE_2D, rgb8, 16, 16, 1);
    run("2d-l8", GL_TEXTURE_2D, l8, 16, 16, 1);
    run("2d-la8", GL_TEXTURE_2D, la8, 8, 8, 1);
    run("2d-a8", GL_TEXTURE_2D, a8, 8, 8, 1);
    run("2d-i8", GL_TEXTURE_2D, i8, 8, 8, 1);
    run("2d-rgba4", GL_TEXTURE_2D, rgba4, 16, 16, 1);
    run("2d-rgb5a1", GL_TEXTURE_2D, rgb5a1, 16, 16, 1);
    run("2d-rgb5", GL_TEXTURE_2D, rgb5, 16, 16, 1);
    run("2d-rgba16", GL_TEXTURE_2D, rgba16, 16, 16, 1);
    struct fmt rgb4 = { GL_RGB4, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, 3 }, r3g3b2 = { GL_R3_G3_B2, GL_RGB, GL_UNSIGNED_BYTE_3_3_2, 3 };
    struct fmt l4a4 = { GL_LUMINANCE4_ALPHA4, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, 2 };
    run("2d-rgb4", GL_TEXTURE_2D, rgb4, 16, 16, 1);
    run("2d-r3g3b2", GL_TEXTURE_2D, r3g3b2, 16, 16, 1);
    run("2d-l4a4", GL_TEXTURE_2D, l4a4, 16, 16, 1);
    run("2d-l16", GL_TEXTURE_2D, l16, 16, 16, 1);
    run("2d-rgb10a2", GL_TEXTURE_2D, rgb10a2, 16, 16, 1);
    run("1d-rgba8", GL_TEXTURE_1D, rgba8, 32, 1, 1);
    run("1d-rgba8-npot", GL_TEXTURE_1D, rgba8, 19, 1, 1);
    run("3d-rgba8", GL_TEXTURE_3D, rgba8, 8, 4, 4);
    run("3d-rgba8-npot", GL_TEXTURE_3D, rgba8, 5, 6, 3);
    run("cube-rgba8", GL_TEXTURE_CUBE_MAP, rgba8, 8, 8, 1);
    return 0;
}
