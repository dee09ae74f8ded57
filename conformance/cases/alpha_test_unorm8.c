/* clause: GL 2.1 §4.1.4 alpha test precision on an RGBA8 buffer: alphas in 1/16 steps around a reference between two unorm8 values, and on one (a tie), every comparison, for flat rectangles and for glDrawPixels(GL_FLOAT); llvmpipe lp_bld_alpha.c converts both to unorm8 before comparing; docs/mesa-findings.md "alpha test" */
#include "case.h"
#define W 64
int main(int argc, char **argv) {
    static const GLenum fn[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    static const float refs[3] = {13.875f / 255, 14.5f / 255, 14.0f / 255 + 1e-7f};
    case_begin(argc, argv, W, 3 * 8 * 2);
    case_window_ortho();
    glShadeModel(GL_FLAT);
    glEnable(GL_ALPHA_TEST);
    static GLfloat px[W * 4];
    for (int i = 0; i < W; i++) { px[4 * i] = 1; px[4 * i + 1] = 0.5f; px[4 * i + 2] = 0; px[4 * i + 3] = (12 + i / 16.0f) / 255; }
    for (int r = 0; r < 3; r++) {
        for (int f = 0; f < 8; f++) {
            int y = (r * 8 + f) * 2;
            glAlphaFunc(fn[f], refs[r]);
            for (int i = 0; i < W; i++) {
                glColor4f(0, 1, 0.25f, (12 + i / 16.0f) / 255);
                glRecti(i, y, i + 1, y + 1);
            }
            glRasterPos2i(0, y + 1);
            glDrawPixels(W, 1, GL_RGBA, GL_FLOAT, px);
            unsigned char row[2][W * 4];
            glReadPixels(0, y, W, 2, GL_RGBA, GL_UNSIGNED_BYTE, row);
            printf("ref %.9g func 0x%04x rect  ", refs[r], fn[f]);
            for (int i = 0; i < W; i++) putchar(row[0][4 * i + 1] ? '1' : '0');
            printf("\n%*s pixels ", 27, "");
            for (int i = 0; i < W; i++) putchar(row[1][4 * i] ? '1' : '0');
            printf("\n");
        }
    }
    return case_finish();
}
