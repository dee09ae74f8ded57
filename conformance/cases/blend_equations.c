/* clause: GL 2.1 §4.1.8 blend equations (GL 1.4 glBlendEquation): FUNC_ADD, FUNC_SUBTRACT, FUNC_REVERSE_SUBTRACT, MIN, MAX (unweighted) with several factor pairs, exact values as text; docs/mesa-findings.md "Blending and logic op" */
#include "case.h"
int main(int argc, char **argv) {
    static const GLenum eq[5] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX};
    static const GLenum f[4][2] = {{GL_ONE, GL_ONE}, {GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA}, {GL_DST_COLOR, GL_SRC_COLOR}, {GL_ONE_MINUS_DST_ALPHA, GL_ZERO}};
    case_begin(argc, argv, 40, 32);
    case_window_ortho();
    glClearColor(0.3f, 0.55f, 0.8f, 0.45f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    for (int e = 0; e < 5; e++)
        for (int k = 0; k < 4; k++) {
            glBlendEquation(eq[e]);
            glBlendFunc(f[k][0], f[k][1]);
            glColor4f(0.7f, 0.2f, 0.95f, 0.6f);
            glRectf(8.0f * e, 8.0f * k, 8.0f * e + 8, 8.0f * k + 4);
            glColor4f(0.1f, 0.9f, 0.4f, 0.25f);
            glRectf(8.0f * e, 8.0f * k + 4, 8.0f * e + 8, 8.0f * k + 8);
            case_print_pixel(8 * e + 3, 8 * k + 1);
            case_print_pixel(8 * e + 3, 8 * k + 5);
        }
    GLint v[2];
    glGetIntegerv(GL_BLEND_EQUATION_RGB, &v[0]);
    glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &v[1]);
    printf("equation rgb 0x%04x alpha 0x%04x\n", v[0], v[1]);
    return case_finish();
}
