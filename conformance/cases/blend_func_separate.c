/* clause: GL 2.1 §4.1.8 glBlendFuncSeparate and glBlendEquationSeparate: separate RGB and alpha factors and equations, GL_SRC_ALPHA_SATURATE as source and destination factor; exact values as text and a smooth triangle */
#include "case.h"
int main(int argc, char **argv) {
    static const GLenum f[8] = {GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA, GL_DST_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA_SATURATE};
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glClearColor(0.6f, 0.25f, 0.45f, 0.3f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    for (int i = 0; i < 8; i++)
        for (int j = 0; j < 8; j++) {
            glBlendFuncSeparate(f[i], f[j], f[(i + 3) & 7], f[(j + 5) & 7]);
            glBlendEquationSeparate((i + j) & 1 ? GL_FUNC_ADD : GL_FUNC_REVERSE_SUBTRACT, j & 2 ? GL_MAX : GL_FUNC_SUBTRACT);
            glColor4f(0.85f, 0.4f, 0.15f, 0.65f);
            glRectf(8.0f * j, 8.0f * i, 8.0f * j + 8, 8.0f * i + 8);
            if (((i + j) & 3) == 0) case_print_pixel(8 * j + 2, 8 * i + 2);
        }
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO);
    glBlendEquation(GL_FUNC_ADD);
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0, 0, 0.1f); glVertex2f(3.3f, 3.1f);
    glColor4f(0, 1, 0, 0.9f); glVertex2f(60.2f, 20.6f);
    glColor4f(0, 0, 1, 0.5f); glVertex2f(20.4f, 61.7f);
    glEnd();
    GLint v[4];
    glGetIntegerv(GL_BLEND_SRC_RGB, &v[0]);
    glGetIntegerv(GL_BLEND_DST_RGB, &v[1]);
    glGetIntegerv(GL_BLEND_SRC_ALPHA, &v[2]);
    glGetIntegerv(GL_BLEND_DST_ALPHA, &v[3]);
    printf("factors 0x%04x 0x%04x 0x%04x 0x%04x\n", v[0], v[1], v[2], v[3]);
    glGetIntegerv(GL_BLEND_SRC, &v[0]);
    glGetIntegerv(GL_BLEND_DST, &v[1]);
    printf("GL_BLEND_SRC 0x%04x GL_BLEND_DST 0x%04x\n", v[0], v[1]);
    return case_finish();
}
