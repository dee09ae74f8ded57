/* clause: GL 1.5 §3.8.12 texture objects: glGenTextures names, glBindTexture creates on first bind and fixes the target, glIsTexture before/after bind, glDeleteTextures unbinds (binding reverts to 0) and frees the name, default texture 0 is a real texture, binding to a different target is INVALID_OPERATION */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    GLuint t[4]; glGenTextures(4, t);
    printf("names %u %u %u %u\n", t[0], t[1], t[2], t[3]);
    printf("IsTexture before bind %d, of 0 %d, of 999 %d\n", glIsTexture(t[0]), glIsTexture(0), glIsTexture(999));
    glBindTexture(GL_TEXTURE_2D, t[0]);
    printf("IsTexture after bind %d\n", glIsTexture(t[0]));
    glBindTexture(GL_TEXTURE_1D, t[0]); tx_err("bind 2D object to 1D");
    glBindTexture(GL_TEXTURE_2D, 777); tx_err("bind unnamed 777");
    printf("IsTexture(777) %d\n", glIsTexture(777));
    GLint b; glGetIntegerv(GL_TEXTURE_BINDING_2D, &b); printf("binding %d\n", b);
    glBindTexture(GL_TEXTURE_2D, t[1]);
    glDeleteTextures(1, &t[1]);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &b); printf("binding after delete %d\n", b);
    printf("IsTexture deleted %d\n", glIsTexture(t[1]));
    GLuint u[2]; glGenTextures(2, u); printf("names after delete %u %u\n", u[0], u[1]);
    glDeleteTextures(1, (GLuint[]){0}); tx_err("delete 0");
    glDeleteTextures(-1, t); tx_err("delete -1");
    glGenTextures(-1, t); tx_err("gen -1");
    glBindTexture(0x1234, t[2]); tx_err("bad target");
    /* texture 0 is the default texture: it textures */
    glBindTexture(GL_TEXTURE_2D, 0);
    tx_upload_random_2d(4, 4, 1901); tx_filter(GL_NEAREST, GL_NEAREST);
    glEnable(GL_TEXTURE_2D); glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    tx_quad(1, 1, 15, 31, 0.01f, 0.02f, 1.01f, 1.02f);
    /* a named object with its own image; rebinding 0 brings the default back */
    glBindTexture(GL_TEXTURE_2D, t[2]); tx_upload_random_2d(2, 2, 1902); tx_filter(GL_NEAREST, GL_NEAREST);
    tx_quad(17, 1, 31, 15, 0.01f, 0.02f, 1.01f, 1.02f);
    glBindTexture(GL_TEXTURE_2D, 0);
    tx_quad(17, 17, 31, 31, 0.01f, 0.02f, 1.01f, 1.02f);
    tx_err("end");
    return case_finish();
}
