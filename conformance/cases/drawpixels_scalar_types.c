/* clause: GL 2.1 §3.6.4 table 3.5/2.9 glDrawPixels of GL_RGBA and GL_LUMINANCE_ALPHA with every scalar type: unsigned types c/(2^b-1), signed types max(c/(2^(b-1)-1), -1) clamped, floats and half floats clamped at the fragment; docs/mesa-findings.md "Pixel path" §3 */
#include "pixel.h"
static GLushort half(float f) {
    union { float f; unsigned u; } v = {f};
    unsigned s = (v.u >> 16) & 0x8000, e = (v.u >> 23) & 0xff, m = v.u & 0x7fffff;
    if (e < 113) return (GLushort)s;
    return (GLushort)(s | ((e - 112) << 10) | (m >> 13));
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 64);
    px_ortho(); px_clear();
    static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT, 0x140B /* GL_HALF_FLOAT */};
    static const char *names[] = {"UNSIGNED_BYTE", "BYTE", "UNSIGNED_SHORT", "SHORT", "UNSIGNED_INT", "INT", "FLOAT", "HALF_FLOAT"};
    static const int size[] = {1, 1, 2, 2, 4, 4, 4, 2};
    for (int f = 0; f < 2; f++) {
        GLenum fmt = f ? GL_LUMINANCE_ALPHA : GL_RGBA;
        int nc = f ? 2 : 4;
        for (int t = 0; t < 8; t++) {
            unsigned char img[6 * 6 * 4 * 4];
            px_fill(img, sizeof img);
            if (types[t] == GL_FLOAT) {
                float *fv = (float *)img;
                for (int i = 0; i < 6 * 6 * nc; i++) fv[i] = px_frand(-0.5f, 1.5f);
            } else if (types[t] == 0x140B) {
                GLushort *hv = (GLushort *)img;
                for (int i = 0; i < 6 * 6 * nc; i++) hv[i] = half(px_frand(-0.5f, 1.5f));
            }
            int x = 2 + t * 11, y = 4 + f * 30;
            glRasterPos2i(x, y);
            glDrawPixels(6, 6, fmt, types[t], img);
            printf("%s %s", f ? "LUMINANCE_ALPHA" : "RGBA", names[t]);
            px_err("");
            for (int k = 0; k < 3; k++) {
                int c = 1 + 2 * k, r = 2 + k;
                const unsigned char *tx = img + (r * 6 + c) * nc * size[t];
                GLubyte p[4]; px_rgba(x + c, y + r, p);
                printf("  texel %d,%d bytes", c, r);
                for (int b = 0; b < nc * size[t]; b++) printf(" %02x", tx[b]);
                printf(" -> %u %u %u %u\n", p[0], p[1], p[2], p[3]);
            }
        }
    }
    px_hash("window", GL_RGBA, 0, 0, 96, 64);
    return case_finish();
}
