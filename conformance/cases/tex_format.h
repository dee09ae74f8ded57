/* Body of the tex_format_* cases: a random 8×8 RGBA8 image stored with internal format TX_IFMT, drawn with
 * REPLACE/NEAREST (left) and MODULATE/LINEAR (right), its level parameters and stored texels (glGetTexImage)
 * printed; /work/probes/texture-sampling/FINDINGS.md §5 (storage) and probe_formats.out. */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    GLubyte *p = tx_random_rgba(8, 8, 1, 0x5eed + TX_IFMT);
    glTexImage2D(GL_TEXTURE_2D, 0, TX_IFMT, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
    tx_err("glTexImage2D");
    tx_print_level(GL_TEXTURE_2D, 0);
    GLubyte back[8 * 8 * 4];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    for (int i = 0; i < 6; i++)
        printf("texel %d: in %u %u %u %u stored %u %u %u %u\n", i * 7, p[i * 28], p[i * 28 + 1], p[i * 28 + 2], p[i * 28 + 3],
               back[i * 28], back[i * 28 + 1], back[i * 28 + 2], back[i * 28 + 3]);
    free(p);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    tx_filter(GL_NEAREST, GL_NEAREST);
    glColor4f(0.8f, 0.6f, 0.4f, 0.9f);
    tx_quad(1, 1, 31, 31, 0.013f, 0.021f, 1.013f, 1.021f);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    tx_filter(GL_LINEAR, GL_LINEAR);
    tx_quad(33, 1, 63, 31, 0.013f, 0.021f, 1.013f, 1.021f);
    return case_finish();
}
