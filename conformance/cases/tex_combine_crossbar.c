/* clause: GL 1.4 §3.8.13 (ARB_texture_env_crossbar) GL_COMBINE sources GL_TEXTURE0/GL_TEXTURE1 name another unit's texture; PREVIOUS on unit 1 is unit 0's result; /work/probes/texenv-fog/FINDINGS.md §2 */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    glActiveTexture(GL_TEXTURE0); tx_new_random_tex(GL_RGBA, 601); glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_SUBTRACT); glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE1); glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_TEXTURE0);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_MODULATE); glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_TEXTURE1); glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR);
    glActiveTexture(GL_TEXTURE1); tx_new_random_tex(GL_RGBA, 602); glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE); glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_PREVIOUS); glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_TEXTURE0); glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_PRIMARY_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_ADD); glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_PREVIOUS); glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_TEXTURE);
    glBegin(GL_QUADS);
    glColor4f(1, 0.2f, 0.1f, 0.9f); glMultiTexCoord2f(GL_TEXTURE0, 0.01f, 0.02f); glMultiTexCoord2f(GL_TEXTURE1, 0.03f, 0.01f); glVertex2f(1, 1);
    glColor4f(0.1f, 0.9f, 0.3f, 0.3f); glMultiTexCoord2f(GL_TEXTURE0, 1.01f, 0.02f); glMultiTexCoord2f(GL_TEXTURE1, 0.03f, 1.51f); glVertex2f(63, 1);
    glColor4f(0.2f, 0.3f, 1, 0.6f); glMultiTexCoord2f(GL_TEXTURE0, 1.01f, 1.02f); glMultiTexCoord2f(GL_TEXTURE1, 1.53f, 1.51f); glVertex2f(63, 63);
    glColor4f(0.9f, 0.9f, 0.2f, 0.1f); glMultiTexCoord2f(GL_TEXTURE0, 0.01f, 1.02f); glMultiTexCoord2f(GL_TEXTURE1, 1.53f, 0.01f); glVertex2f(1, 63);
    glEnd();
    tx_err("end");
    return case_finish();
}
