/* Format/type tables and a C decoder of client pixel data (GL 1.5 formats/types). */
#ifndef FMT_H
#define FMT_H
typedef struct { GLenum e; const char *n; } Named;
static const Named FORMATS[] = {
    {GL_RED, "RED"}, {GL_GREEN, "GREEN"}, {GL_BLUE, "BLUE"}, {GL_ALPHA, "ALPHA"}, {GL_RGB, "RGB"}, {GL_RGBA, "RGBA"},
    {GL_BGR, "BGR"}, {GL_BGRA, "BGRA"}, {GL_LUMINANCE, "LUMINANCE"}, {GL_LUMINANCE_ALPHA, "LUMINANCE_ALPHA"}};
static const Named TYPES[] = {
    {GL_UNSIGNED_BYTE, "UNSIGNED_BYTE"}, {GL_BYTE, "BYTE"}, {GL_UNSIGNED_SHORT, "UNSIGNED_SHORT"}, {GL_SHORT, "SHORT"},
    {GL_UNSIGNED_INT, "UNSIGNED_INT"}, {GL_INT, "INT"}, {GL_FLOAT, "FLOAT"},
    {GL_UNSIGNED_BYTE_3_3_2, "UNSIGNED_BYTE_3_3_2"}, {GL_UNSIGNED_BYTE_2_3_3_REV, "UNSIGNED_BYTE_2_3_3_REV"},
    {GL_UNSIGNED_SHORT_5_6_5, "UNSIGNED_SHORT_5_6_5"}, {GL_UNSIGNED_SHORT_5_6_5_REV, "UNSIGNED_SHORT_5_6_5_REV"},
    {GL_UNSIGNED_SHORT_4_4_4_4, "UNSIGNED_SHORT_4_4_4_4"}, {GL_UNSIGNED_SHORT_4_4_4_4_REV, "UNSIGNED_SHORT_4_4_4_4_REV"},
    {GL_UNSIGNED_SHORT_5_5_5_1, "UNSIGNED_SHORT_5_5_5_1"}, {GL_UNSIGNED_SHORT_1_5_5_5_REV, "UNSIGNED_SHORT_1_5_5_5_REV"},
    {GL_UNSIGNED_INT_8_8_8_8, "UNSIGNED_INT_8_8_8_8"}, {GL_UNSIGNED_INT_8_8_8_8_REV, "UNSIGNED_INT_8_8_8_8_REV"},
    {GL_UNSIGNED_INT_10_10_10_2, "UNSIGNED_INT_10_10_10_2"}, {GL_UNSIGNED_INT_2_10_10_10_REV, "UNSIGNED_INT_2_10_10_10_REV"}};
#define NFORMATS (int)(sizeof FORMATS / sizeof FORMATS[0])
#define NTYPES (int)(sizeof TYPES / sizeof TYPES[0])

static int ncomp(GLenum f) {
    switch (f) { case GL_RGB: case GL_BGR: return 3; case GL_RGBA: case GL_BGRA: return 4; case GL_LUMINANCE_ALPHA: return 2; default: return 1; }
}
/* packed layout: bits per component from MSB for non-REV; from LSB for REV */
static int packed_info(GLenum t, int *bytes, int bits[4], int *rev) {
    *rev = 0;
    switch (t) {
    case GL_UNSIGNED_BYTE_3_3_2: *bytes = 1; bits[0] = 3; bits[1] = 3; bits[2] = 2; return 3;
    case GL_UNSIGNED_BYTE_2_3_3_REV: *bytes = 1; bits[0] = 3; bits[1] = 3; bits[2] = 2; *rev = 1; return 3;
    case GL_UNSIGNED_SHORT_5_6_5: *bytes = 2; bits[0] = 5; bits[1] = 6; bits[2] = 5; return 3;
    case GL_UNSIGNED_SHORT_5_6_5_REV: *bytes = 2; bits[0] = 5; bits[1] = 6; bits[2] = 5; *rev = 1; return 3;
    case GL_UNSIGNED_SHORT_4_4_4_4: *bytes = 2; bits[0] = bits[1] = bits[2] = bits[3] = 4; return 4;
    case GL_UNSIGNED_SHORT_4_4_4_4_REV: *bytes = 2; bits[0] = bits[1] = bits[2] = bits[3] = 4; *rev = 1; return 4;
    case GL_UNSIGNED_SHORT_5_5_5_1: *bytes = 2; bits[0] = bits[1] = bits[2] = 5; bits[3] = 1; return 4;
    case GL_UNSIGNED_SHORT_1_5_5_5_REV: *bytes = 2; bits[0] = bits[1] = bits[2] = 5; bits[3] = 1; *rev = 1; return 4;
    case GL_UNSIGNED_INT_8_8_8_8: *bytes = 4; bits[0] = bits[1] = bits[2] = bits[3] = 8; return 4;
    case GL_UNSIGNED_INT_8_8_8_8_REV: *bytes = 4; bits[0] = bits[1] = bits[2] = bits[3] = 8; *rev = 1; return 4;
    case GL_UNSIGNED_INT_10_10_10_2: *bytes = 4; bits[0] = bits[1] = bits[2] = 10; bits[3] = 2; return 4;
    case GL_UNSIGNED_INT_2_10_10_10_REV: *bytes = 4; bits[0] = bits[1] = bits[2] = 10; bits[3] = 2; *rev = 1; return 4;
    }
    return 0;
}
static int type_size(GLenum t) {
    switch (t) { case GL_UNSIGNED_BYTE: case GL_BYTE: return 1; case GL_UNSIGNED_SHORT: case GL_SHORT: return 2;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return 4; }
    int b, bits[4], r; packed_info(t, &b, bits, &r); return b;
}
static int valid_combo(GLenum f, GLenum t) {
    int b, bits[4], r, n = packed_info(t, &b, bits, &r);
    if (!n) return 1;
    if (n == 3) return f == GL_RGB;
    return f == GL_RGBA || f == GL_BGRA;
}
static int pixel_bytes(GLenum f, GLenum t) {
    int b, bits[4], r; if (packed_info(t, &b, bits, &r)) return b; return ncomp(f) * type_size(t);
}
/* component kinds */
enum { K_UNORM, K_SNORM, K_FLOAT };
typedef struct { int kind, bits; double raw; } Comp;
/* decode pixel i components in format order */
static int decode(GLenum f, GLenum t, const unsigned char *px, Comp c[4]) {
    int b, bits[4], rev, n = packed_info(t, &b, bits, &rev);
    if (n) {
        uint32_t v = b == 1 ? px[0] : b == 2 ? *(const uint16_t *)px : *(const uint32_t *)px;
        int total = b * 8, pos = rev ? 0 : total;
        for (int i = 0; i < n; i++) {
            int sh;
            if (rev) { sh = pos; pos += bits[i]; } else { pos -= bits[i]; sh = pos; }
            c[i].kind = K_UNORM; c[i].bits = bits[i]; c[i].raw = (v >> sh) & ((1u << bits[i]) - 1);
        }
        return n;
    }
    n = ncomp(f);
    for (int i = 0; i < n; i++) {
        const unsigned char *p = px + i * type_size(t);
        switch (t) {
        case GL_UNSIGNED_BYTE: c[i].kind = K_UNORM; c[i].bits = 8; c[i].raw = p[0]; break;
        case GL_BYTE: c[i].kind = K_SNORM; c[i].bits = 8; c[i].raw = (int8_t)p[0]; break;
        case GL_UNSIGNED_SHORT: c[i].kind = K_UNORM; c[i].bits = 16; c[i].raw = *(const uint16_t *)p; break;
        case GL_SHORT: c[i].kind = K_SNORM; c[i].bits = 16; c[i].raw = *(const int16_t *)p; break;
        case GL_UNSIGNED_INT: c[i].kind = K_UNORM; c[i].bits = 32; c[i].raw = *(const uint32_t *)p; break;
        case GL_INT: c[i].kind = K_SNORM; c[i].bits = 32; c[i].raw = *(const int32_t *)p; break;
        case GL_FLOAT: c[i].kind = K_FLOAT; c[i].bits = 32; c[i].raw = *(const float *)p; break;
        }
    }
    return n;
}
/* where component i of format f goes in RGBA; luminance -> 'L' (index 4) */
static int comp_dest(GLenum f, int i) {
    switch (f) {
    case GL_RED: return 0; case GL_GREEN: return 1; case GL_BLUE: return 2; case GL_ALPHA: return 3;
    case GL_RGB: case GL_RGBA: return i;
    case GL_BGR: case GL_BGRA: return i == 0 ? 2 : i == 2 ? 0 : i;
    case GL_LUMINANCE: return 4; case GL_LUMINANCE_ALPHA: return i == 0 ? 4 : 3;
    }
    return -1;
}
#endif
