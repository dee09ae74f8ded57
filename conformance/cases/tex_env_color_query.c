/* clause: GL 1.5 §3.8.13/§6.1.3 GL_TEXTURE_ENV_COLOR is clamped to [0,1] when set, per unit, queried by fv and iv; glGetTexEnv of the combine state defaults; bad pnames and values */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    GLfloat f[4]; GLint iv[4];
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, f); case_print4f("default", f);
    GLfloat c[4] = {1.5f, -0.5f, 0.25f, 0.75f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, f); case_print4f("after (1.5,-0.5,0.25,0.75)", f);
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, iv); case_print4i("as iv", iv);
    GLint ic[4] = {2147483647, 1073741824, 0, -5};
    glTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, ic);
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, f); case_print4f("after iv", f);
    glActiveTexture(GL_TEXTURE1);
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, f); case_print4f("unit 1", f);
    glActiveTexture(GL_TEXTURE0);
    static const GLenum q[] = {GL_COMBINE_RGB, GL_COMBINE_ALPHA, GL_SOURCE0_RGB, GL_SOURCE1_RGB, GL_SOURCE2_RGB, GL_SOURCE0_ALPHA, GL_SOURCE1_ALPHA, GL_SOURCE2_ALPHA,
                               GL_OPERAND0_RGB, GL_OPERAND1_RGB, GL_OPERAND2_RGB, GL_OPERAND0_ALPHA, GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA};
    for (unsigned i = 0; i < sizeof q / sizeof q[0]; i++) { GLint v = -7; glGetTexEnviv(GL_TEXTURE_ENV, q[i], &v); printf("pname 0x%x: 0x%x\n", q[i], v); }
    GLfloat s; glGetTexEnvfv(GL_TEXTURE_ENV, GL_RGB_SCALE, &s); printf("rgb scale %g\n", s);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 3.0f); tx_err("RGB_SCALE 3");
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 4.0f); tx_err("ALPHA_SCALE 4");
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LINEAR); tx_err("mode GL_LINEAR");
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGB); tx_err("COMBINE_ALPHA DOT3_RGB");
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE3); tx_err("SOURCE0_RGB TEXTURE3");
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE9); tx_err("SOURCE0_RGB TEXTURE9");
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_COLOR); tx_err("OPERAND0_ALPHA SRC_COLOR");
    glTexEnvi(GL_TEXTURE_ENV, 0x1234, 0); tx_err("bad pname");
    glTexEnvi(0x1234, GL_TEXTURE_ENV_MODE, GL_ADD); tx_err("bad target");
    GLint v = -7; glGetTexEnviv(GL_TEXTURE_ENV, 0x1234, &v); tx_err("get bad pname");
    return case_finish();
}
