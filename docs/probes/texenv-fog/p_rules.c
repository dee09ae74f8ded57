/* run: gcc -O1 -o p_rules p_rules.c -lOSMesa -lGL -lm && ST_DEBUG=nir LP_NUM_THREADS=0 ./p_rules N 2>&1 | sh fsonly.sh /dev/stdin
 * One-unit GL_COMBINE configurations to look at how nir_opt_algebraic rewrites them (NIR dump). */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>
#include <unistd.h>
int main(int argc, char **argv) {
    int n = argc > 1 ? atoi(argv[1]) : 0;
    ctx_open(4, 4, GL_UNSIGNED_BYTE);
    unsigned char t[4] = {100, 150, 200, 250};
    GLuint tx; glGenTextures(1, &tx); glBindTexture(GL_TEXTURE_2D, tx);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    GLenum s0 = GL_PRIMARY_COLOR, o0 = GL_SRC_COLOR, s1 = GL_PRIMARY_COLOR, o1 = GL_ONE_MINUS_SRC_COLOR, f = GL_ADD_SIGNED;
    if (n == 1) { s0 = GL_TEXTURE; o0 = GL_SRC_COLOR; s1 = GL_TEXTURE; o1 = GL_ONE_MINUS_SRC_COLOR; }
    if (n == 2) { s0 = GL_PRIMARY_COLOR; o0 = GL_ONE_MINUS_SRC_COLOR; s1 = GL_PRIMARY_COLOR; o1 = GL_SRC_COLOR; }
    if (n == 3) { o0 = GL_ONE_MINUS_SRC_COLOR; s1 = GL_TEXTURE; o1 = GL_SRC_COLOR; }
    if (n == 4) { s0 = GL_TEXTURE; o0 = GL_SRC_COLOR; o1 = GL_ONE_MINUS_SRC_COLOR; }
    if (n == 5) { o0 = GL_SRC_COLOR; s1 = GL_TEXTURE; o1 = GL_SRC_COLOR; }
    if (n == 6) { o0 = GL_ONE_MINUS_SRC_COLOR; s1 = GL_TEXTURE; o1 = GL_ONE_MINUS_SRC_COLOR; }
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, f);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, s0); glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, o0);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, s1); glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, o1);
    glBegin(GL_TRIANGLES);
    for (int v = 0; v < 3; v++) { glColor4f(0.2f, 0.4f, 0.6f, 0.8f); glTexCoord2f(0.5f, 0.5f); glVertex2f(v == 1 ? 1 : -1, v == 2 ? 1 : -1); }
    glEnd(); glFinish();
    fflush(stdout); _exit(0);
}
