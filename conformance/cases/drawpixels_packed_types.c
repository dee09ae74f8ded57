/* clause: GL 2.1 §3.6.4 tables 3.8-3.10 glDrawPixels of every packed type (and EXT_packed_float GL_UNSIGNED_INT_10F_11F_11F_REV, GL_UNSIGNED_INT_5_9_9_9_REV) with each format it allows; docs/mesa-findings.md "Pixel path" §3 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 128, 64);
    px_ortho(); px_clear();
    struct { GLenum type, fmt; int size; const char *name; } t[] = {
        {GL_UNSIGNED_BYTE_3_3_2, GL_RGB, 1, "3_3_2 RGB"}, {GL_UNSIGNED_BYTE_2_3_3_REV, GL_RGB, 1, "2_3_3_REV RGB"},
        {GL_UNSIGNED_SHORT_5_6_5, GL_RGB, 2, "5_6_5 RGB"}, {GL_UNSIGNED_SHORT_5_6_5_REV, GL_RGB, 2, "5_6_5_REV RGB"},
        {GL_UNSIGNED_SHORT_4_4_4_4, GL_RGBA, 2, "4_4_4_4 RGBA"}, {GL_UNSIGNED_SHORT_4_4_4_4, GL_BGRA, 2, "4_4_4_4 BGRA"},
        {GL_UNSIGNED_SHORT_4_4_4_4, 0x8000, 2, "4_4_4_4 ABGR"}, {GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_RGBA, 2, "4_4_4_4_REV RGBA"},
        {GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_BGRA, 2, "4_4_4_4_REV BGRA"}, {GL_UNSIGNED_SHORT_5_5_5_1, GL_RGBA, 2, "5_5_5_1 RGBA"},
        {GL_UNSIGNED_SHORT_5_5_5_1, GL_BGRA, 2, "5_5_5_1 BGRA"}, {GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_RGBA, 2, "1_5_5_5_REV RGBA"},
        {GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_BGRA, 2, "1_5_5_5_REV BGRA"}, {GL_UNSIGNED_INT_8_8_8_8, GL_RGBA, 4, "8_8_8_8 RGBA"},
        {GL_UNSIGNED_INT_8_8_8_8, GL_BGRA, 4, "8_8_8_8 BGRA"}, {GL_UNSIGNED_INT_8_8_8_8, 0x8000, 4, "8_8_8_8 ABGR"},
        {GL_UNSIGNED_INT_8_8_8_8_REV, GL_RGBA, 4, "8_8_8_8_REV RGBA"}, {GL_UNSIGNED_INT_8_8_8_8_REV, GL_BGRA, 4, "8_8_8_8_REV BGRA"},
        {GL_UNSIGNED_INT_10_10_10_2, GL_RGBA, 4, "10_10_10_2 RGBA"}, {GL_UNSIGNED_INT_10_10_10_2, GL_BGRA, 4, "10_10_10_2 BGRA"},
        {GL_UNSIGNED_INT_2_10_10_10_REV, GL_RGBA, 4, "2_10_10_10_REV RGBA"}, {GL_UNSIGNED_INT_2_10_10_10_REV, GL_BGRA, 4, "2_10_10_10_REV BGRA"},
        {0x8C3B /* 10F_11F_11F_REV */, GL_RGB, 4, "10F_11F_11F_REV RGB"}, {0x8C3E /* 5_9_9_9_REV */, GL_RGB, 4, "5_9_9_9_REV RGB"},
    };
    int n = sizeof t / sizeof t[0];
    for (int i = 0; i < n; i++) {
        unsigned char img[5 * 5 * 4];
        px_fill(img, sizeof img);
        if (t[i].type == 0x8C3B || t[i].type == 0x8C3E) {
            /* keep the float exponents small: values around [0, 2) */
            for (int k = 0; k < 25; k++) {
                uint32_t v = px_rand();
                if (t[i].type == 0x8C3B) v &= ~((1u << 30) | (1u << 25) | (1u << 14) | (1u << 9) | (1u << 30));
                else v = (v & 0x07ffffffu) | (15u << 27);
                memcpy(img + 4 * k, &v, 4);
            }
        }
        int x = 2 + (i % 12) * 10, y = 4 + (i / 12) * 30;
        glRasterPos2i(x, y);
        glDrawPixels(5, 5, t[i].fmt, t[i].type, img);
        printf("%s", t[i].name); px_err("");
        for (int k = 0; k < 2; k++) {
            int c = 1 + 2 * k, r = 1 + 2 * k;
            GLubyte p[4]; px_rgba(x + c, y + r, p);
            printf("  texel %d,%d bytes", c, r);
            for (int b = 0; b < t[i].size; b++) printf(" %02x", img[(r * 5 + c) * t[i].size + b]);
            printf(" -> %u %u %u %u\n", p[0], p[1], p[2], p[3]);
        }
    }
    px_hash("window", GL_RGBA, 0, 0, 128, 64);
    return case_finish();
}
