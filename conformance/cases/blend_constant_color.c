/* clause: GL 2.1 §4.1.8 glBlendColor and the constant factors (CONSTANT_COLOR, ONE_MINUS_CONSTANT_COLOR, CONSTANT_ALPHA, ONE_MINUS_CONSTANT_ALPHA), constant values outside [0, 1], glGet GL_BLEND_COLOR; docs/mesa-findings.md "Blending and logic op" */
#include "case.h"
int main(int argc, char **argv) {
    static const GLenum f[4] = {GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA};
    static const GLfloat cc[4][4] = {{0.2f, 0.5f, 0.8f, 0.35f}, {1.5f, -0.5f, 0.5f / 255, 2}, {0.999f, 0.001f, 0.5f, 0.5f}, {0.3f, 0.6f, 0.9f, -1}};
    case_begin(argc, argv, 32, 32);
    case_window_ortho();
    glClearColor(0.4f, 0.7f, 0.1f, 0.6f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    for (int c = 0; c < 4; c++) {
        glBlendColor(cc[c][0], cc[c][1], cc[c][2], cc[c][3]);
        for (int s = 0; s < 4; s++) {
            glBlendFunc(f[s], f[(s + c) & 3]);
            glColor4f(0.9f, 0.35f, 0.6f, 0.8f);
            glRectf(8.0f * s, 8.0f * c, 8.0f * s + 8, 8.0f * c + 8);
            case_print_pixel(8 * s + 4, 8 * c + 4);
        }
        GLfloat g[4];
        glGetFloatv(GL_BLEND_COLOR, g);
        case_print4f("GL_BLEND_COLOR", g);
    }
    return case_finish();
}
