/* clause: GL 1.5 §3.8.2 glTexSubImage2D replaces a region (with unpack skip/row length, a BGRA and a packed type), other texels unchanged; errors for out-of-range regions and undefined levels; mipmap level 1 sub-update */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    tx_upload_random_mips(8, 8, 5);
    GLubyte *s = tx_random_rgba(8, 8, 1, 6);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 8); glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1); glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 1, 3, 5, GL_BGRA, GL_UNSIGNED_BYTE, s);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0); glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0); glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    tx_err("sub 3x5 at 2,1");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 6, 6, 2, 2, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, s);
    tx_err("sub 565 at 6,6");
    glTexSubImage2D(GL_TEXTURE_2D, 1, 1, 0, 3, 2, GL_RGBA, GL_UNSIGNED_BYTE, s + 100);
    tx_err("sub level 1");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 7, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, s); tx_err("x+w > width");
    glTexSubImage2D(GL_TEXTURE_2D, 0, -1, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, s); tx_err("x < 0");
    glTexSubImage2D(GL_TEXTURE_2D, 5, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, s); tx_err("level 5 undefined");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, s); tx_err("RGBA with 565");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, s); tx_err("empty");
    GLubyte back[64 * 4];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    for (int y = 0; y < 8; y++) { printf("row %d:", y); for (int x = 0; x < 8; x++) printf(" %02x%02x%02x%02x", back[(y*8+x)*4], back[(y*8+x)*4+1], back[(y*8+x)*4+2], back[(y*8+x)*4+3]); printf("\n"); }
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    tx_filter(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
    tx_quad(0, 0, 32, 32, 0, 0, 1, 1);
    tx_quad(36, 4, 44, 12, 0, 0, 2, 2);
    free(s);
    return case_finish();
}
