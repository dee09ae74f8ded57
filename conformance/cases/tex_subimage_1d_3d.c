/* clause: GL 1.5 §3.8.2 glTexSubImage1D/3D, glCopyTexImage1D, glCopyTexSubImage1D/3D update 1D and 3D textures; glGetTexImage reads them back; errors for out-of-range regions */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0.5f, 0, 1); glVertex2f(0, 0); glColor4f(0, 1, 0.5f, 0.5f); glVertex2f(32, 0); glColor4f(0.5f, 0, 1, 0.2f); glVertex2f(0, 32);
    glEnd();
    GLubyte *s = tx_random_rgba(4, 4, 4, 91);
    GLuint t[2]; glGenTextures(2, t);
    glBindTexture(GL_TEXTURE_1D, t[0]);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, s);
    glTexSubImage1D(GL_TEXTURE_1D, 0, 2, 3, GL_RGBA, GL_UNSIGNED_BYTE, s + 64);
    glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 6, 3, 5, 2);
    glTexSubImage1D(GL_TEXTURE_1D, 0, 7, 2, GL_RGBA, GL_UNSIGNED_BYTE, s); tx_err("1D x+w > width");
    GLubyte b[256];
    glGetTexImage(GL_TEXTURE_1D, 0, GL_RGBA, GL_UNSIGNED_BYTE, b);
    printf("1D:"); for (int i = 0; i < 8; i++) printf(" %02x%02x%02x%02x", b[i*4], b[i*4+1], b[i*4+2], b[i*4+3]); printf("\n");
    glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGB8, 4, 6, 8, 0);
    glGetTexImage(GL_TEXTURE_1D, 0, GL_RGBA, GL_UNSIGNED_BYTE, b);
    printf("1D copy:"); for (int i = 0; i < 8; i++) printf(" %02x%02x%02x%02x", b[i*4], b[i*4+1], b[i*4+2], b[i*4+3]); printf("\n");
    glBindTexture(GL_TEXTURE_3D, t[1]);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, s);
    glTexSubImage3D(GL_TEXTURE_3D, 0, 1, 1, 1, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, s + 128);
    glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 3, 10, 12, 2, 2);
    glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 3, 1, 1, 2, GL_RGBA, GL_UNSIGNED_BYTE, s); tx_err("3D z+d > depth");
    glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, b);
    for (int z = 0; z < 4; z++) { printf("3D slice %d:", z); for (int i = 0; i < 16; i++) printf(" %02x%02x%02x", b[(z*16+i)*4], b[(z*16+i)*4+1], b[(z*16+i)*4+2]); printf("\n"); }
    tx_err("end");
    glClear(GL_COLOR_BUFFER_BIT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBindTexture(GL_TEXTURE_1D, t[0]);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_1D);
    tx_quad(0, 0, 32, 16, 0, 0, 1, 1);
    glDisable(GL_TEXTURE_1D);
    free(s);
    return case_finish();
}
