/* clause: GL 1.5 §3.8.2 glCopyTexImage2D copies a framebuffer rectangle (RGBA8, RGB, LUMINANCE, NPOT 5×3) into a texture, which is then drawn; rectangle partly outside the window; errors for bad border/size */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0, 0, 1); glVertex2f(0, 0); glColor4f(0, 1, 0, 0.5f); glVertex2f(32, 0); glColor4f(0, 0, 1, 0.2f); glVertex2f(0, 32);
    glEnd();
    GLuint t[4]; glGenTextures(4, t);
    static const GLenum fmts[4] = {GL_RGBA8, GL_RGB, GL_LUMINANCE, GL_RGBA};
    for (int i = 0; i < 4; i++) {
        glBindTexture(GL_TEXTURE_2D, t[i]);
        if (i < 3) glCopyTexImage2D(GL_TEXTURE_2D, 0, fmts[i], 3, 2, 16, 16, 0);
        else glCopyTexImage2D(GL_TEXTURE_2D, 0, fmts[i], 60, 10, 5, 3, 0); /* partly outside: undefined texels avoided below */
        tx_filter(GL_NEAREST, GL_NEAREST);
        tx_print_level(GL_TEXTURE_2D, 0);
    }
    tx_err("copies");
    glBindTexture(GL_TEXTURE_2D, t[3]);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 5, 3, 0);
    tx_print_level(GL_TEXTURE_2D, 0);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 2); tx_err("border 2");
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, -1, 4, 0); tx_err("width -1");
    glCopyTexImage2D(GL_TEXTURE_2D, 0, 0x1234, 0, 0, 4, 4, 0); tx_err("bad internal format");
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, 4, 4, 0); tx_err("depth from depth buffer");
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    for (int i = 0; i < 4; i++) {
        glBindTexture(GL_TEXTURE_2D, t[i]);
        tx_quad((i & 1) * 32 + 1, (i >> 1) * 32 + 1, (i & 1) * 32 + 31, (i >> 1) * 32 + 31, 0, 0, 1, 1);
    }
    return case_finish();
}
