/* clause: GL 2.1 §4.1.8, §4.1.10 blending equations, constant colour and logic op on an OSMesa GL_FLOAT buffer: a logic op does nothing there (llvmpipe's float blend path), blending is in float */
#include "case.h"
int main(int argc, char **argv) {
    (void)argc;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    static GLfloat buf[16 * 16 * 4];
    if (!OSMesaMakeCurrent(ctx, buf, GL_FLOAT, 16, 16)) return 2;
    case_info();
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 16, 0, 16, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.25f, 0.5f, 0.75f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE);
    glColor4f(0.1f, 0.2f, 0.4f, 0.5f);
    glRectf(0, 0, 8, 8);
    glBlendEquation(GL_MAX);
    glRectf(8, 0, 16, 8);
    glBlendEquation(GL_FUNC_ADD);
    glBlendColor(0.3f, 0.6f, 0.9f, 0.2f);
    glBlendFuncSeparate(GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_ALPHA, GL_ONE, GL_ZERO);
    glRectf(0, 8, 8, 16);
    glDisable(GL_BLEND);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glColor4f(0.9f, 0.1f, 0.6f, 1);
    glRectf(8, 8, 16, 16);
    glDisable(GL_COLOR_LOGIC_OP);
    glFinish();
    const int pts[4][2] = {{3, 3}, {12, 3}, {3, 12}, {12, 12}};
    for (int i = 0; i < 4; i++) {
        const GLfloat *p = &buf[(pts[i][1] * 16 + pts[i][0]) * 4];
        printf("pixel %d,%d: %.7g %.7g %.7g %.7g\n", pts[i][0], pts[i][1], p[0], p[1], p[2], p[3]);
    }
    case_errors("end");
    OSMesaDestroyContext(ctx);
    return 0;
}
