/* clause: GL 2.1 §4.3.2 tables 3.8-3.10 glReadPixels into every packed type with each format it allows (3_3_2 .. 2_10_10_10_REV, ABGR for 4444/8888, 10F_11F_11F_REV, 5_9_9_9_REV): checksums and the value of pixel 257; docs/mesa-findings.md "Pixel path" §5 */
#include "pixel.h"
#define W 40
#define H 24
static unsigned char fb[W * H * 4], buf[W * H * 4 + 64];
int main(int argc, char **argv) {
    case_begin(argc, argv, W, H);
    px_fill(fb, sizeof fb);
    for (int i = 0; i < 256; i++) { fb[4 * i] = (unsigned char)i; fb[4 * i + 1] = (unsigned char)(255 - i); fb[4 * i + 2] = (unsigned char)(i ^ 0xa5); fb[4 * i + 3] = (unsigned char)(i * 3); }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1); glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glWindowPos2i(0, 0); glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, fb);
    struct { GLenum type, fmt; int size; const char *name; } t[] = {
        {GL_UNSIGNED_BYTE_3_3_2, GL_RGB, 1, "3_3_2 RGB"}, {GL_UNSIGNED_BYTE_2_3_3_REV, GL_RGB, 1, "2_3_3_REV RGB"},
        {GL_UNSIGNED_BYTE_3_3_2, GL_BGR, 1, "3_3_2 BGR"},
        {GL_UNSIGNED_SHORT_5_6_5, GL_RGB, 2, "5_6_5 RGB"}, {GL_UNSIGNED_SHORT_5_6_5_REV, GL_RGB, 2, "5_6_5_REV RGB"},
        {GL_UNSIGNED_SHORT_4_4_4_4, GL_RGBA, 2, "4_4_4_4 RGBA"}, {GL_UNSIGNED_SHORT_4_4_4_4, GL_BGRA, 2, "4_4_4_4 BGRA"},
        {GL_UNSIGNED_SHORT_4_4_4_4, 0x8000, 2, "4_4_4_4 ABGR"}, {GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_RGBA, 2, "4_4_4_4_REV RGBA"},
        {GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_BGRA, 2, "4_4_4_4_REV BGRA"}, {GL_UNSIGNED_SHORT_5_5_5_1, GL_RGBA, 2, "5_5_5_1 RGBA"},
        {GL_UNSIGNED_SHORT_5_5_5_1, GL_BGRA, 2, "5_5_5_1 BGRA"}, {GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_RGBA, 2, "1_5_5_5_REV RGBA"},
        {GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_BGRA, 2, "1_5_5_5_REV BGRA"}, {GL_UNSIGNED_INT_8_8_8_8, GL_RGBA, 4, "8_8_8_8 RGBA"},
        {GL_UNSIGNED_INT_8_8_8_8, GL_BGRA, 4, "8_8_8_8 BGRA"}, {GL_UNSIGNED_INT_8_8_8_8, 0x8000, 4, "8_8_8_8 ABGR"},
        {GL_UNSIGNED_INT_8_8_8_8_REV, GL_RGBA, 4, "8_8_8_8_REV RGBA"}, {GL_UNSIGNED_INT_8_8_8_8_REV, GL_BGRA, 4, "8_8_8_8_REV BGRA"},
        {GL_UNSIGNED_INT_8_8_8_8_REV, 0x8000, 4, "8_8_8_8_REV ABGR"},
        {GL_UNSIGNED_INT_10_10_10_2, GL_RGBA, 4, "10_10_10_2 RGBA"}, {GL_UNSIGNED_INT_10_10_10_2, GL_BGRA, 4, "10_10_10_2 BGRA"},
        {GL_UNSIGNED_INT_2_10_10_10_REV, GL_RGBA, 4, "2_10_10_10_REV RGBA"}, {GL_UNSIGNED_INT_2_10_10_10_REV, GL_BGRA, 4, "2_10_10_10_REV BGRA"},
        {0x8C3B, GL_RGB, 4, "10F_11F_11F_REV RGB"}, {0x8C3E, GL_RGB, 4, "5_9_9_9_REV RGB"},
        {GL_UNSIGNED_SHORT_5_6_5, GL_RGBA, 2, "5_6_5 RGBA (error)"}, {GL_UNSIGNED_SHORT_4_4_4_4, GL_RGB, 2, "4_4_4_4 RGB (error)"},
    };
    int n = sizeof t / sizeof t[0];
    for (int i = 0; i < n; i++) {
        memset(buf, 0xab, sizeof buf);
        glReadPixels(0, 0, W, H, t[i].fmt, t[i].type, buf);
        GLenum e = glGetError();
        size_t len = (size_t)W * H * t[i].size;
        printf("%-22s %s fnv %08x tail %02x px257", t[i].name, px_err_name(e), px_fnv(buf, len), buf[len]);
        for (int b = 0; b < t[i].size; b++) printf(" %02x", buf[257 * t[i].size + b]);
        printf("\n");
    }
    return case_finish();
}
