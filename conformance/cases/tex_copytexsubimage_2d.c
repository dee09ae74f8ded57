/* clause: GL 1.5 §3.8.2 glCopyTexSubImage2D copies a framebuffer rectangle into part of a texture (RGBA8 and RGB5_A1 destinations, level 1), errors for out-of-range regions and undefined levels */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor4f(1, 1, 0, 1); glVertex2f(0, 0); glColor4f(0, 1, 1, 0.5f); glVertex2f(32, 0); glColor4f(1, 0, 1, 0.2f); glVertex2f(0, 32);
    glEnd();
    GLuint t[2]; glGenTextures(2, t);
    glBindTexture(GL_TEXTURE_2D, t[0]);
    tx_upload_random_mips(8, 8, 71);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 2, 4, 4, 5, 3); tx_err("sub 5x3 at 1,2 from 4,4");
    glCopyTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 10, 2, 2, 2); tx_err("level 1");
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 6, 0, 0, 0, 3, 1); tx_err("x+w > width");
    glCopyTexSubImage2D(GL_TEXTURE_2D, 6, 0, 0, 0, 0, 1, 1); tx_err("level 6 undefined");
    glBindTexture(GL_TEXTURE_2D, t[1]);
    GLubyte *s = tx_random_rgba(4, 4, 1, 72);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB5_A1, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, s);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 9, 3, 2, 3); tx_err("RGB5_A1");
    GLuint fresh; glGenTextures(1, &fresh); glBindTexture(GL_TEXTURE_2D, fresh);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 1, 1); tx_err("no image");
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBindTexture(GL_TEXTURE_2D, t[0]); tx_filter(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
    tx_quad(1, 1, 25, 25, 0, 0, 1, 1);
    tx_quad(27, 1, 31, 5, 0, 0, 1, 1);
    glBindTexture(GL_TEXTURE_2D, t[1]); tx_filter(GL_NEAREST, GL_NEAREST);
    tx_quad(33, 1, 63, 31, 0, 0, 1, 1);
    free(s);
    return case_finish();
}
