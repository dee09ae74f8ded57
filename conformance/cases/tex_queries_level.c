/* clause: GL 1.5 §6.1.3 glGetTexLevelParameter for 1D/2D/3D/cube faces and proxies, defined and undefined levels, level beyond the maximum, and its errors (cube map target itself, bad pname, negative level) */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    GLubyte *p = tx_random_rgba(8, 8, 4, 1);
    GLuint t[4]; glGenTextures(4, t);
    glBindTexture(GL_TEXTURE_1D, t[0]); glTexImage1D(GL_TEXTURE_1D, 0, GL_LUMINANCE12_ALPHA4, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
    glBindTexture(GL_TEXTURE_2D, t[1]); glTexImage2D(GL_TEXTURE_2D, 1, GL_RGB5, 5, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
    glBindTexture(GL_TEXTURE_3D, t[2]); glTexImage3D(GL_TEXTURE_3D, 0, GL_INTENSITY8, 8, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
    glBindTexture(GL_TEXTURE_CUBE_MAP, t[3]); glTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, GL_RGBA4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
    tx_print_level(GL_TEXTURE_1D, 0);
    tx_print_level(GL_TEXTURE_2D, 0);
    tx_print_level(GL_TEXTURE_2D, 1);
    tx_print_level(GL_TEXTURE_3D, 0);
    tx_print_level(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0);
    tx_print_level(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0);
    tx_print_level(GL_TEXTURE_2D, 14);
    tx_print_level(GL_TEXTURE_2D, 15);
    tx_print_level(GL_TEXTURE_2D, -1);
    tx_print_level(GL_TEXTURE_3D, 12);
    tx_print_level(GL_TEXTURE_CUBE_MAP, 0);
    tx_print_level(GL_PROXY_TEXTURE_2D, 0);
    GLint v; glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, 0x1234, &v); tx_err("bad pname");
    glGetTexLevelParameteriv(0x1234, 0, GL_TEXTURE_WIDTH, &v); tx_err("bad target");
    GLfloat f; glGetTexLevelParameterfv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, &f); printf("fv width %g\n", f);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_COMPRESSED_IMAGE_SIZE, &v); tx_err("compressed size of uncompressed");
    GLint m; glGetIntegerv(GL_MAX_TEXTURE_SIZE, &m); printf("max 2D %d\n", m);
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &m); printf("max 3D %d\n", m);
    free(p);
    return case_finish();
}
