/* clause: GL 1.5 §6.1.14 glPushAttrib(GL_TEXTURE_BIT) saves and restores every unit's bindings, env, texgen and enables and the active unit; GL_ENABLE_BIT the target and texgen enables; the texture object parameters are restored for the bound objects; drawn after the pop */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    GLuint a = tx_new_random_tex(GL_RGB, 1101); tx_filter(GL_NEAREST, GL_NEAREST);
    GLuint b = tx_new_random_tex(GL_RGBA, 1102);
    glBindTexture(GL_TEXTURE_2D, a);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE1);
    glPushAttrib(GL_TEXTURE_BIT);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, b);
    tx_filter(GL_LINEAR, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, a);
    tx_wrap(GL_CLAMP_TO_EDGE, GL_CLAMP);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_GEN_S);
    glPopAttrib();
    GLint v; glGetIntegerv(GL_ACTIVE_TEXTURE, &v); printf("active after pop 0x%x\n", v);
    glActiveTexture(GL_TEXTURE0);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &v); printf("binding %d (a=%u)\n", v, a);
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &v); printf("env mode 0x%x\n", v);
    printf("2D %d gen s %d\n", glIsEnabled(GL_TEXTURE_2D), glIsEnabled(GL_TEXTURE_GEN_S));
    tx_print_texparam_i("a wrap s", GL_TEXTURE_2D, GL_TEXTURE_WRAP_S);
    tx_colour_quad(1, 1, 31, 31);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_TEXTURE_2D); glEnable(GL_TEXTURE_1D); glEnable(GL_TEXTURE_GEN_T);
    glPopAttrib();
    printf("after ENABLE_BIT pop: 1D %d 2D %d gen t %d\n", glIsEnabled(GL_TEXTURE_1D), glIsEnabled(GL_TEXTURE_2D), glIsEnabled(GL_TEXTURE_GEN_T));
    glBindTexture(GL_TEXTURE_2D, b);
    tx_print_texparam_i("b min filter", GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER);
    tx_colour_quad(33, 1, 63, 31);
    tx_err("end");
    return case_finish();
}
