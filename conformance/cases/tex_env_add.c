/* clause: GL 1.5 §3.8.13 tables 3.22-3.23 GL_TEXTURE_ENV_MODE GL_ADD for each base format (strips: ALPHA, LUMINANCE, LUMINANCE_ALPHA, INTENSITY, RGB, RGBA) with smooth primary colours and GL_TEXTURE_ENV_COLOR; /work/probes/texenv-fog/FINDINGS.md §2 */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 32);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    static const GLenum f[6] = {GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA};
    GLfloat ec[4] = {0.3f, 0.8f, 0.55f, 0.35f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, ec);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glEnable(GL_TEXTURE_2D);
    for (int i = 0; i < 6; i++) { tx_new_random_tex(f[i], 200 + i); tx_colour_quad(16 * i, 0, 16 * i + 16, 32); }
    GLint mode; glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode); printf("env mode 0x%x\n", mode);
    return case_finish();
}
