/* clause: GL 2.1 §4.3.2 glReadPixels of alpha from colour buffers without alpha bits (OSMESA_RGB, OSMESA_RGB_565, alpha only for the latter) reads 1.0 in every type, after a full clear with alpha 0.25 (mesa-behaviour.md §5: llvmpipe corrupts partial draws into 3-byte targets, so only full clears); BGRA and LUMINANCE_ALPHA too */
#include "osmesa_case.h"
static void reads(const char *what, int colour) {
    GLubyte ub[4]; GLushort us[4]; GLfloat f[4]; GLuint ui[2]; GLbyte b[4]; GLshort s[2];
    glReadPixels(3, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, ub);
    glReadPixels(3, 4, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT, us);
    glReadPixels(3, 4, 1, 1, GL_RGBA, GL_FLOAT, f);
    if (colour) printf("%s: RGBA ubyte %u %u %u %u ushort %u %u %u %u float %.9g %.9g %.9g %.9g\n", what, ub[0], ub[1], ub[2], ub[3], us[0], us[1], us[2], us[3], f[0], f[1], f[2], f[3]);
    GLubyte ub3 = ub[3]; GLushort us3 = us[3]; GLfloat f3 = f[3];
    glReadPixels(3, 4, 1, 1, GL_ALPHA, GL_FLOAT, f);
    glReadPixels(3, 4, 1, 1, GL_ALPHA, GL_UNSIGNED_INT, ui);
    glReadPixels(3, 4, 1, 1, GL_ALPHA, GL_BYTE, b);
    glReadPixels(3, 4, 1, 1, GL_ALPHA, GL_SHORT, s);
    printf("%s:\n", what);
    printf("  RGBA alpha ubyte %u ushort %u float %.9g\n", ub3, us3, f3);
    printf("  ALPHA float %.9g uint %u byte %d short %d\n", f[0], ui[0], b[0], s[0]);
    glReadPixels(3, 4, 1, 1, GL_BGRA, GL_UNSIGNED_BYTE, ub);
    glReadPixels(3, 4, 1, 1, GL_LUMINANCE_ALPHA, GL_FLOAT, f);
    if (colour) printf("  BGRA ubyte %u %u %u %u LUMINANCE_ALPHA float %.9g %.9g\n", ub[0], ub[1], ub[2], ub[3], f[0], f[1]);
    glReadPixels(3, 4, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, us);
    glReadPixels(3, 4, 1, 1, GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, ui);
    if (colour) printf("  4_4_4_4 0x%04x 2_10_10_10_REV 0x%08x\n", us[0], ui[0]);
    GLint a; glGetIntegerv(GL_ALPHA_BITS, &a); printf("  GL_ALPHA_BITS %d\n", a);
    case_errors(what);
}
int main(int argc, char **argv) {
    (void)argc; (void)argv;
    enum { W = 8, H = 8 };
    static unsigned char buf[W * H * 8];
    /* OSMESA_RGB_565: alpha only (fixedgl keeps its colours unquantized, docs/mesa-findings.md);
       an OSMESA_RGB GL_UNSIGNED_SHORT buffer reads black after the clear on llvmpipe: not used. */
    struct { GLenum f, t; const char *n; } fm[] = {{OSMESA_RGB, GL_UNSIGNED_BYTE, "OSMESA_RGB ubyte"}, {OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5, "OSMESA_RGB_565"}};
    for (int k = 0; k < 2; k++) {
        OSMesaContext ctx = OSMesaCreateContextExt(fm[k].f, 16, 0, 0, NULL);
        if (!ctx || !OSMesaMakeCurrent(ctx, buf, fm[k].t, W, H)) { printf("%s: no context\n", fm[k].n); continue; }
        if (k == 0) case_info();
        glClearColor(0.25f, 0.5f, 0.75f, 0.25f);
        glClear(GL_COLOR_BUFFER_BIT);
        reads(fm[k].n, k == 0);
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        OSMesaDestroyContext(ctx);
    }
    return 0;
}
