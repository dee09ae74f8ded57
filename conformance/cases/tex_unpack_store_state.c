/* clause: GL 1.5 §3.6.4 the unpack state applies to glTexImage2D: UNPACK_ROW_LENGTH, SKIP_PIXELS, SKIP_ROWS, ALIGNMENT 8 and 1, SWAP_BYTES with GL_UNSIGNED_SHORT; glGetTexImage reads the stored texels */
#include "tex.h"
static void dump(const char *what, int w, int h) {
    GLubyte back[16 * 16 * 4];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    printf("%s:", what);
    for (int i = 0; i < w * h; i++) printf(" %02x%02x%02x%02x", back[i * 4], back[i * 4 + 1], back[i * 4 + 2], back[i * 4 + 3]);
    printf("\n");
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    GLubyte *src = tx_random_rgba(16, 16, 1, 99);
    GLuint t[3]; glGenTextures(3, t);
    glBindTexture(GL_TEXTURE_2D, t[0]);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 7); glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2); glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 3, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, src);
    dump("row length 7 skip 2,1 align 8 RGB 3x4", 3, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0); glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0); glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBindTexture(GL_TEXTURE_2D, t[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 3, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, src);
    dump("align 1 RGB 3x4", 3, 4);
    glBindTexture(GL_TEXTURE_2D, t[2]);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16, 4, 4, 0, GL_RGBA, GL_UNSIGNED_SHORT, src);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, 0);
    dump("swap bytes ushort RGBA 4x4", 4, 4);
    tx_err("uploads");
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    for (int i = 0; i < 3; i++) {
        glBindTexture(GL_TEXTURE_2D, t[i]);
        tx_filter(GL_NEAREST, GL_NEAREST);
        tx_quad(1 + 21 * i, 1, 21 + 21 * i, 31, 0, 0, 1, 1);
    }
    free(src);
    return case_finish();
}
