/* Body of the tex_unpack_* cases: a 5×4 image of random bytes in format TX_FMT / type TX_TYPE (floats in
 * [-0.2, 1.2] for GL_FLOAT), default GL_UNPACK_ALIGNMENT 4, stored as TX_IFMT, drawn NEAREST/REPLACE, and the
 * stored texels read back with glGetTexImage(GL_RGBA, GL_UNSIGNED_BYTE); GL 1.5 §3.6.4/§3.8.1. */
#include "tex.h"
#ifndef TX_IFMT
#define TX_IFMT GL_RGBA8
#endif
int main(int argc, char **argv) {
    case_begin(argc, argv, 40, 32);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    unsigned char data[4096];
    tx_seed = 0xabcd + TX_TYPE + TX_FMT;
    for (int i = 0; i < 4096; i++) data[i] = (unsigned char)(tx_rand() >> 9);
    if (TX_TYPE == GL_FLOAT) {
        float *f = (float *)data;
        for (int i = 0; i < 1024; i++) f[i] = -0.2f + 1.4f * (float)(tx_rand() >> 8) / 16777216.0f;
    }
    glTexImage2D(GL_TEXTURE_2D, 0, TX_IFMT, 5, 4, 0, TX_FMT, TX_TYPE, data);
    tx_err("glTexImage2D");
    tx_print_level(GL_TEXTURE_2D, 0);
    GLubyte back[5 * 4 * 4];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    for (int y = 0; y < 4; y++) {
        printf("row %d:", y);
        for (int x = 0; x < 5; x++) printf(" %u,%u,%u,%u", back[(y * 5 + x) * 4], back[(y * 5 + x) * 4 + 1], back[(y * 5 + x) * 4 + 2], back[(y * 5 + x) * 4 + 3]);
        printf("\n");
    }
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    tx_filter(GL_NEAREST, GL_NEAREST);
    tx_quad(0, 0, 40, 32, 0, 0, 1, 1);
    return case_finish();
}
