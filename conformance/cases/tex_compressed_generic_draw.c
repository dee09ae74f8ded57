/* clause: GL 1.3 §3.8.3 a generic GL_COMPRESSED_RGBA/RGB internal format is a request only: Mesa stores it uncompressed (or not), and the texture draws exactly as Mesa samples what it stored, LINEAR */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D); glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    tx_new_random_tex(GL_COMPRESSED_RGBA, 2601); tx_quad(1, 1, 31, 31, 0.013f, 0.021f, 1.013f, 1.021f);
    tx_new_random_tex(GL_COMPRESSED_RGB, 2602); tx_quad(33, 1, 63, 31, 0.013f, 0.021f, 1.013f, 1.021f);
    tx_print_level(GL_TEXTURE_2D, 0);
    GLubyte b[8 * 8 * 4];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    for (int k = 0; k < 2; k++) {
        glBindTexture(GL_TEXTURE_2D, k + 1);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, b);
        printf("texture %d decoded:", k + 1);
        for (int i = 0; i < 64; i++) printf(" %02x%02x%02x%02x", b[i * 4], b[i * 4 + 1], b[i * 4 + 2], b[i * 4 + 3]);
        printf("\n");
    }
    return case_finish();
}
