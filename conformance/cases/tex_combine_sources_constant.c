/* clause: GL 1.3 §3.8.13 (ARB_texture_env_combine/dot3) GL_COMBINE with sources CONSTANT, TEXTURE and PRIMARY_COLOR in swapped argument positions; top: RGB texture, bottom: LUMINANCE_ALPHA texture; /work/probes/texenv-fog/FINDINGS.md §2 */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    GLfloat ec[4] = {0.3f, 0.8f, 0.55f, 0.35f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, ec);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_ADD_SIGNED);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_MODULATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE); glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR); glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_CONSTANT);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_TEXTURE); glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR); glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_ALPHA, GL_CONSTANT);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_CONSTANT); glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_TEXTURE); glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_CONSTANT); glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR);
    glEnable(GL_TEXTURE_2D);
    tx_new_random_tex(GL_RGBA, 301); tx_colour_quad(0, 32, 64, 64);
    tx_new_random_tex(GL_LUMINANCE_ALPHA, 302); tx_colour_quad(0, 0, 64, 32);
    GLint v; glGetTexEnviv(GL_TEXTURE_ENV, GL_COMBINE_RGB, &v); printf("combine rgb 0x%x\n", v);
    glGetTexEnviv(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, &v); printf("combine alpha 0x%x\n", v);
    tx_err("end");
    return case_finish();
}
