/* clause: GL 1.5 §3.8.1 glTexImage1D/2D/3D errors exactly as Mesa: bad target/internal format/format/type, negative or oversized sizes, bad border, level out of range, format-type mismatches, NPOT accepted, cube faces not square, inside glBegin/glEnd; a failed call leaves the old image */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    GLubyte d[4096] = {0};
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, d); tx_err("good 4x4");
    glTexImage2D(0x1234, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, d); tx_err("bad target");
    glTexImage2D(GL_TEXTURE_1D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, d); tx_err("1D target to TexImage2D");
    glTexImage2D(GL_TEXTURE_2D, 0, 0x1234, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, d); tx_err("bad internal format");
    glTexImage2D(GL_TEXTURE_2D, 0, 5, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, d); tx_err("internal format 5");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, 0x1234, GL_UNSIGNED_BYTE, d); tx_err("bad format");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, 0x1234, d); tx_err("bad type");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_BITMAP, d); tx_err("GL_BITMAP type");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, d); tx_err("COLOR_INDEX format");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, d); tx_err("RGB with 4444");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, -1, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, d); tx_err("width -1");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, d); tx_err("border 2");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, -1, GL_RGBA, GL_UNSIGNED_BYTE, d); tx_err("border -1");
    glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, d); tx_err("level -1");
    glTexImage2D(GL_TEXTURE_2D, 15, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, d); tx_err("level 15");
    glTexImage2D(GL_TEXTURE_2D, 3, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, d); tx_err("level 3 8x8 (too big for level 3 of max)");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 32768, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL); tx_err("width 32768");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 7, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, d); tx_err("NPOT 7x3");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, d); tx_err("0x0");
    tx_print_level(GL_TEXTURE_2D, 0);
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA8, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, d); tx_err("cube face 4x2");
    glTexImage2D(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, d); tx_err("cube map target itself");
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA8, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, d); tx_err("1D border 1 width 4");
    glTexImage1D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, d); tx_err("1D call on 2D target");
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 4, 4, -2, 0, GL_RGBA, GL_UNSIGNED_BYTE, d); tx_err("3D depth -2");
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 4096, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL); tx_err("3D width 4096");
    glBegin(GL_TRIANGLES); glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, d); glEnd(); tx_err("inside Begin/End");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, 0x1234, d); tx_err("sub bad type");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, d); tx_err("sub width -1");
    return case_finish();
}
