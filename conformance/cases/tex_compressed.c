/* clause: GL 1.3 §3.8.3 compressed textures as llvmpipe exposes them to a GL 1.x context: GL_NUM_COMPRESSED_TEXTURE_FORMATS and the list, generic GL_COMPRESSED_RGB/RGBA/LUMINANCE internal formats (what Mesa stores, GL_TEXTURE_COMPRESSED), glCompressedTexImage2D with S3TC DXT1/DXT5 blocks drawn NEAREST, glGetCompressedTexImage, and the errors */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    GLint n = -1; glGetIntegerv(GL_NUM_COMPRESSED_TEXTURE_FORMATS, &n); printf("num compressed formats %d\n", n);
    GLint f[64]; glGetIntegerv(GL_COMPRESSED_TEXTURE_FORMATS, f);
    printf("formats:"); for (int i = 0; i < n && i < 64; i++) printf(" 0x%x", f[i]); printf("\n");
    GLubyte *p = tx_random_rgba(8, 8, 1, 2501);
    static const GLenum gen[3] = {GL_COMPRESSED_RGB, GL_COMPRESSED_RGBA, GL_COMPRESSED_LUMINANCE};
    GLuint t[5]; glGenTextures(5, t);
    for (int i = 0; i < 3; i++) {
        glBindTexture(GL_TEXTURE_2D, t[i]);
        glTexImage2D(GL_TEXTURE_2D, 0, gen[i], 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
        tx_print_level(GL_TEXTURE_2D, 0);
    }
    tx_err("generic");
    /* DXT1: one 4x4 block = c0 (565), c1 (565), 32 bits of 2-bit indices */
    GLubyte dxt1[4 * 8], dxt5[4 * 16];
    tx_seed = 77;
    for (int i = 0; i < 32; i++) dxt1[i] = (GLubyte)(tx_rand() >> 7);
    for (int i = 0; i < 64; i++) dxt5[i] = (GLubyte)(tx_rand() >> 7);
    glBindTexture(GL_TEXTURE_2D, t[3]);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, 8, 0, 32, dxt1); tx_err("DXT1 8x8");
    tx_print_level(GL_TEXTURE_2D, 0);
    GLint sz; glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED_IMAGE_SIZE, &sz); printf("DXT1 image size %d\n", sz);
    GLubyte back[64]; memset(back, 0, sizeof back);
    glGetCompressedTexImage(GL_TEXTURE_2D, 0, back); tx_err("GetCompressedTexImage");
    printf("DXT1 round trip %s\n", memcmp(back, dxt1, 32) ? "differs" : "same");
    tx_filter(GL_NEAREST, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, t[4]);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 8, 8, 0, 64, dxt5); tx_err("DXT5 8x8");
    tx_filter(GL_NEAREST, GL_NEAREST);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 8, 8, 0, 63, dxt5); tx_err("DXT5 wrong size");
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, 64, dxt5); tx_err("uncompressed format");
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA, 8, 8, 0, 64, dxt5); tx_err("generic format");
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 4, 0, 4, 4, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 16, dxt5 + 48); tx_err("sub block");
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 2, 0, 4, 4, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 16, dxt5); tx_err("sub unaligned");
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED_IMAGE_SIZE, &sz); printf("DXT5 image size %d\n", sz);
    glEnable(GL_TEXTURE_2D); glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBindTexture(GL_TEXTURE_2D, t[3]); tx_quad(1, 1, 31, 31, 0, 0, 1, 1);
    glBindTexture(GL_TEXTURE_2D, t[4]); tx_quad(33, 1, 63, 31, 0, 0, 1, 1);
    GLint h; glGetIntegerv(GL_TEXTURE_COMPRESSION_HINT, &h); printf("hint 0x%x\n", h);
    free(p);
    return case_finish();
}
