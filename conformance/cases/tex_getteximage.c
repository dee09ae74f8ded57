/* clause: GL 1.5 §6.1.4 glGetTexImage packs a stored image in several formats and types (RGBA/ubyte, BGRA, RGB/float, LUMINANCE of RGB, ALPHA, 565, pack alignment and row length) and its errors */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    GLubyte *s = tx_random_rgba(3, 2, 1, 81);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 3, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, s);
    GLubyte b[256]; GLfloat f[64]; GLushort us[16];
    memset(us, 0xab, sizeof us); /* the 565 rows are padded to 8 bytes: padding stays 0xabab */
    memset(b, 0xee, sizeof b);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_BGRA, GL_UNSIGNED_BYTE, b);
    printf("BGRA (pack alignment 4):"); for (int i = 0; i < 28; i++) printf(" %u", b[i]); printf("\n");
    memset(b, 0xee, sizeof b);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_BYTE, b);
    printf("RGB (alignment 4, rows padded):"); for (int i = 0; i < 24; i++) printf(" %u", b[i]); printf("\n");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_FLOAT, f);
    printf("RGB float:"); for (int i = 0; i < 6; i++) printf(" %.7g", f[i]); printf("\n");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE, GL_FLOAT, f);
    printf("LUMINANCE float:"); for (int i = 0; i < 6; i++) printf(" %.7g", f[i]); printf("\n");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_ALPHA, GL_UNSIGNED_BYTE, b);
    printf("ALPHA:"); for (int i = 0; i < 8; i++) printf(" %u", b[i]); printf("\n");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, us);
    printf("565:"); for (int i = 0; i < 6; i++) printf(" %04x", us[i]); printf("\n");
    glPixelStorei(GL_PACK_ROW_LENGTH, 5); glPixelStorei(GL_PACK_ALIGNMENT, 1);
    memset(b, 0xee, sizeof b);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RED, GL_UNSIGNED_BYTE, b);
    printf("RED row length 5:"); for (int i = 0; i < 10; i++) printf(" %u", b[i]); printf("\n");
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    tx_err("gets");
    glGetTexImage(GL_TEXTURE_2D, 1, GL_RGBA, GL_UNSIGNED_BYTE, b); tx_err("level 1 undefined");
    glGetTexImage(GL_TEXTURE_2D, -1, GL_RGBA, GL_UNSIGNED_BYTE, b); tx_err("level -1");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, b); tx_err("RGBA with 565");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, b); tx_err("depth of a colour texture");
    glGetTexImage(GL_TEXTURE_2D, 0, 0x1234, GL_UNSIGNED_BYTE, b); tx_err("bad format");
    glGetTexImage(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, b); tx_err("proxy target");
    glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, b); tx_err("3D with no image");
    free(s);
    return case_finish();
}
