/* clause: GL 1.5 §5.4 texture commands in display lists: glBindTexture, glTexImage2D (data copied at compile time), glTexParameter, glTexEnv, glTexGen, glTexCoord, glMultiTexCoord and glActiveTexture are compiled and executed; glGenTextures/glDeleteTextures/glIsTexture are not compiled */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    GLuint t[2]; glGenTextures(2, t);
    GLubyte *p = tx_random_rgba(4, 4, 1, 1001);
    GLuint l = glGenLists(2);
    glNewList(l, GL_COMPILE);
    glBindTexture(GL_TEXTURE_2D, t[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glEndList();
    memset(p, 0, 64); /* the list keeps its own copy */
    GLint b = -1; glGetIntegerv(GL_TEXTURE_BINDING_2D, &b); printf("binding after compile %d\n", b);
    glNewList(l + 1, GL_COMPILE);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, t[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 2, 2, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, "\x20\xe0\x90\x50");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    GLfloat ps[4] = {0.05f, 0, 0, 0};
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR); glTexGenfv(GL_T, GL_OBJECT_PLANE, ps); glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    glBegin(GL_QUADS);
    glColor3f(1, 0.8f, 0.6f);
    glTexCoord2f(0.01f, 0.02f); glMultiTexCoord2f(GL_TEXTURE1, 0.1f, 0); glVertex2f(2, 2);
    glTexCoord2f(1.01f, 0.02f); glMultiTexCoord2f(GL_TEXTURE1, 0.9f, 0); glVertex2f(62, 2);
    glTexCoord2f(1.01f, 1.02f); glMultiTexCoord2f(GL_TEXTURE1, 0.9f, 0); glVertex2f(62, 62);
    glTexCoord2f(0.01f, 1.02f); glMultiTexCoord2f(GL_TEXTURE1, 0.1f, 0); glVertex2f(2, 62);
    glEnd();
    glEndList();
    printf("unit 1 2D enabled after compile %d\n", (glActiveTexture(GL_TEXTURE1), glIsEnabled(GL_TEXTURE_2D)));
    glActiveTexture(GL_TEXTURE0);
    glCallList(l); glCallList(l + 1);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &b); printf("unit 0 binding after call %d\n", b);
    glActiveTexture(GL_TEXTURE1); glGetIntegerv(GL_TEXTURE_BINDING_2D, &b); printf("unit 1 binding after call %d\n", b);
    GLint w; glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w); printf("unit 1 width %d\n", w);
    glActiveTexture(GL_TEXTURE0);
    free(p);
    tx_err("end");
    return case_finish();
}
