/* clause: GL 2.1 §4.1.10 logical operation: GL_COLOR_LOGIC_OP with all sixteen glLogicOp opcodes on RGBA8 over a smooth destination; replaces blending; colour mask after it; GL_INDEX_LOGIC_OP has no effect in RGBA; docs/mesa-findings.md "Blending and logic op" */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 48);
    case_window_ortho();
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS);   /* the destination */
    glColor4f(0.1f, 0.9f, 0.3f, 0.2f); glVertex2f(0, 0);
    glColor4f(0.8f, 0.2f, 0.6f, 0.9f); glVertex2f(64, 0);
    glColor4f(0.4f, 0.5f, 1.0f, 0.4f); glVertex2f(64, 48);
    glColor4f(0.0f, 0.3f, 0.7f, 1.0f); glVertex2f(0, 48);
    glEnd();
    glEnable(GL_COLOR_LOGIC_OP);
    for (int i = 0; i < 16; i++) {
        glLogicOp(GL_CLEAR + i);
        if (i == 5) glEnable(GL_BLEND);     /* ignored while the logic op is on */
        glBlendFunc(GL_ONE, GL_ONE);
        float x = (i % 8) * 8, y = (i / 8) * 16;
        glBegin(GL_TRIANGLES);
        glColor4f(0.9f, 0.1f, 0.5f, 0.3f); glVertex2f(x + 0.2f, y + 0.3f);
        glColor4f(0.2f, 0.7f, 0.9f, 0.8f); glVertex2f(x + 7.9f, y + 0.4f);
        glColor4f(0.6f, 0.4f, 0.1f, 0.6f); glVertex2f(x + 4.1f, y + 15.8f);
        glEnd();
        case_print_pixel((int)x + 4, (int)y + 4);
    }
    glDisable(GL_BLEND);
    glLogicOp(GL_XOR);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    glColor4f(1, 1, 1, 1);
    glRectf(0, 32, 32, 40);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_COLOR_LOGIC_OP);
    glEnable(GL_INDEX_LOGIC_OP);
    glLogicOp(GL_INVERT);
    glColor4f(0.25f, 0.5f, 0.75f, 1);
    glRectf(32, 32, 64, 40);
    glDisable(GL_INDEX_LOGIC_OP);
    case_print_pixel(10, 35);
    case_print_pixel(40, 35);
    GLint op;
    glGetIntegerv(GL_LOGIC_OP_MODE, &op);
    printf("GL_LOGIC_OP_MODE 0x%04x color %d index %d\n", op, glIsEnabled(GL_COLOR_LOGIC_OP), glIsEnabled(GL_INDEX_LOGIC_OP));
    glLogicOp(GL_SET + 1);
    case_errors("glLogicOp(GL_SET + 1)");
    glLogicOp(GL_CLEAR - 1);
    case_errors("glLogicOp(GL_CLEAR - 1)");
    return case_finish();
}
