/* clause: EXT_texture_mirror_clamp / ATI_texture_mirror_once (exposed by llvmpipe in a GL 1.x context): wrap modes GL_MIRROR_CLAMP_EXT, GL_MIRROR_CLAMP_TO_EDGE_EXT and GL_MIRROR_CLAMP_TO_BORDER_EXT accepted by glTexParameter and sampled, LINEAR */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 32);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT);
    static const GLenum m[3] = {GL_MIRROR_CLAMP_EXT, GL_MIRROR_CLAMP_TO_EDGE_EXT, GL_MIRROR_CLAMP_TO_BORDER_EXT};
    GLfloat bc[4] = {1.0f, 1.0f, 0.0f, 1.0f};
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    for (int i = 0; i < 3; i++) {
        tx_new_random_tex(GL_RGBA, 2201 + i);
        tx_wrap(m[i], m[i]);
        tx_err("wrap mode");
        glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bc);
        tx_quad(1 + 32 * i, 1, 31 + 32 * i, 31, -1.07f, -0.93f, 2.11f, 1.89f);
        tx_print_texparam_i("wrap s", GL_TEXTURE_2D, GL_TEXTURE_WRAP_S);
    }
    return case_finish();
}
