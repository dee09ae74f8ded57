/* clause: GL 1.4 §3.8.8 GL_GENERATE_MIPMAP: levels base+1… are regenerated from the base image with Mesa's box filter on glTexImage2D and glTexSubImage2D (NPOT 13×6 and POT 16×16), read back with glGetTexImage; /work/probes/texture-sampling/probe_mipgen.out */
#include "tex.h"
static void dump_levels(int n) {
    GLubyte b[16 * 16 * 4];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    for (int l = 1; l <= n; l++) {
        GLint w = 0, h = 0;
        glGetTexLevelParameteriv(GL_TEXTURE_2D, l, GL_TEXTURE_WIDTH, &w); glGetTexLevelParameteriv(GL_TEXTURE_2D, l, GL_TEXTURE_HEIGHT, &h);
        glGetTexImage(GL_TEXTURE_2D, l, GL_RGBA, GL_UNSIGNED_BYTE, b);
        printf("level %d %dx%d:", l, w, h);
        for (int i = 0; i < w * h && i < 12; i++) printf(" %02x%02x%02x%02x", b[i*4], b[i*4+1], b[i*4+2], b[i*4+3]);
        printf("\n");
    }
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GLuint t[2]; glGenTextures(2, t);
    glBindTexture(GL_TEXTURE_2D, t[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    tx_print_texparam_i("generate mipmap", GL_TEXTURE_2D, GL_GENERATE_MIPMAP);
    GLubyte *s = tx_random_rgba(16, 16, 1, 101);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 13, 6, 0, GL_RGBA, GL_UNSIGNED_BYTE, s);
    dump_levels(3);
    glBindTexture(GL_TEXTURE_2D, t[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB5_A1, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, s);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 6, 6, GL_RGBA, GL_UNSIGNED_BYTE, s + 400);
    dump_levels(4);
    glHint(GL_GENERATE_MIPMAP_HINT, GL_NICEST); tx_err("hint");
    GLint hnt; glGetIntegerv(GL_GENERATE_MIPMAP_HINT, &hnt); printf("hint 0x%x\n", hnt);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    for (int i = 0; i < 2; i++) {
        glViewport(32 * i, 0, 32, 32); tx_persp_setup();
        glBindTexture(GL_TEXTURE_2D, t[i]); tx_filter(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
        tx_floor(3.0f);
    }
    free(s);
    return case_finish();
}
