/* clause: GL 1.4 §3.8.8 GL_GENERATE_MIPMAP for LUMINANCE_ALPHA, ALPHA, INTENSITY and RGB 5×5 images and a 1D texture: generated level texels read back; /work/probes/texture-sampling/probe_mipgen.out */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    GLubyte *s = tx_random_rgba(8, 8, 1, 111);
    static const GLenum f[4] = {GL_LUMINANCE_ALPHA, GL_ALPHA, GL_INTENSITY, GL_RGB};
    GLuint t[5]; glGenTextures(5, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1); glPixelStorei(GL_PACK_ALIGNMENT, 1);
    GLubyte b[256];
    for (int i = 0; i < 4; i++) {
        glBindTexture(GL_TEXTURE_2D, t[i]);
        glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
        glTexImage2D(GL_TEXTURE_2D, 0, f[i], 5, 5, 0, GL_RGBA, GL_UNSIGNED_BYTE, s);
        for (int l = 1; l <= 2; l++) {
            glGetTexImage(GL_TEXTURE_2D, l, GL_RGBA, GL_UNSIGNED_BYTE, b);
            printf("format 0x%x level %d:", f[i], l);
            for (int k = 0; k < (l == 1 ? 4 : 1); k++) printf(" %u,%u,%u,%u", b[k*4], b[k*4+1], b[k*4+2], b[k*4+3]);
            printf("\n");
        }
    }
    glBindTexture(GL_TEXTURE_1D, t[4]);
    glTexParameteri(GL_TEXTURE_1D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA8, 7, 0, GL_RGBA, GL_UNSIGNED_BYTE, s);
    for (int l = 1; l <= 2; l++) {
        glGetTexImage(GL_TEXTURE_1D, l, GL_RGBA, GL_UNSIGNED_BYTE, b);
        printf("1D level %d:", l);
        for (int k = 0; k < (l == 1 ? 3 : 1); k++) printf(" %u,%u,%u,%u", b[k*4], b[k*4+1], b[k*4+2], b[k*4+3]);
        printf("\n");
    }
    tx_err("end");
    free(s);
    return case_finish();
}
