/* clause: GL 1.3 §3.8.3 S3TC decoding exactly as llvmpipe's sampler (gallivm lp_bld_format_s3tc.c: lerp23 and pavgb colours, lerpdxta alphas): random DXT1 RGB/RGBA, DXT3 and DXT5 blocks and generic LUMINANCE/LUMINANCE_ALPHA (LATC) images read back with glGetTexImage and drawn LINEAR */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 64);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    static const GLenum f[4] = {GL_COMPRESSED_RGB_S3TC_DXT1_EXT, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, GL_COMPRESSED_RGBA_S3TC_DXT3_EXT, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT};
    static const int bytes[4] = {8, 8, 16, 16};
    GLuint t[6]; glGenTextures(6, t);
    GLubyte blk[16 * 16 * 16];
    glPixelStorei(GL_PACK_ALIGNMENT, 1); glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    GLubyte back[16 * 16 * 4];
    glEnable(GL_TEXTURE_2D); glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    for (int k = 0; k < 6; k++) {
        glBindTexture(GL_TEXTURE_2D, t[k]);
        if (k < 4) {
            tx_seed = 3000 + k;
            for (int i = 0; i < 16 * bytes[k]; i++) blk[i] = (GLubyte)(tx_rand() >> 9);
            /* half the blocks with c0 <= c1 (3-colour DXT1), half with a0 <= a1 (6-value DXT5) */
            for (int b = 0; b < 16; b += 2) {
                GLubyte *c = blk + b * bytes[k] + (bytes[k] == 16 ? 8 : 0);
                GLubyte t0 = c[0], t1 = c[1]; c[0] = c[2]; c[1] = c[3]; c[2] = t0; c[3] = t1;
                if (bytes[k] == 16 && k == 3) { GLubyte *a = blk + b * 16; GLubyte x = a[0]; a[0] = a[1]; a[1] = x; }
            }
            glCompressedTexImage2D(GL_TEXTURE_2D, 0, f[k], 16, 16, 0, 16 * bytes[k], blk);
        } else {
            GLubyte *p = tx_random_rgba(16, 16, 1, 3100 + k);
            glTexImage2D(GL_TEXTURE_2D, 0, k == 4 ? GL_COMPRESSED_LUMINANCE : GL_COMPRESSED_LUMINANCE_ALPHA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
            free(p);
        }
        tx_err("upload");
        GLint ifmt; glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &ifmt);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
        printf("texture %d (0x%x):", k, ifmt);
        for (int i = 0; i < 256; i += 3) printf(" %02x%02x%02x%02x", back[i * 4], back[i * 4 + 1], back[i * 4 + 2], back[i * 4 + 3]);
        printf("\n");
        tx_filter(GL_LINEAR, GL_LINEAR);
        tx_quad((k % 3) * 32 + 1, (k / 3) * 32 + 1, (k % 3) * 32 + 31, (k / 3) * 32 + 31, 0.013f, 0.021f, 1.013f, 1.021f);
    }
    return case_finish();
}
