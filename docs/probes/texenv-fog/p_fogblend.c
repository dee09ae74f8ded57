/* run: gcc -O1 -ffp-contract=off -o p_fogblend p_fogblend.c -lOSMesa -lGL -lm && LP_NUM_THREADS=0 ./p_fogblend > p_fogblend.out
 * Exact float arithmetic of the fog blend, seen in a GL_FLOAT colour buffer: linear fog start 0 end 1 (f = 1 - fogc
 * computed as fogc*-1 + 1), flat colour, constant fog coordinate per quad.  Tests candidate formulas. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>
static unsigned rs = 7;
static float rf(void) { rs = rs * 1103515245u + 12345u; return (float)((rs >> 8) & 0xffffff) / 16777216.0f; }
int main(void) {
    ctx_open(64, 64, GL_FLOAT);
    glMatrixMode(GL_PROJECTION); glOrtho(0, 64, 0, 64, -1, 1);
    glShadeModel(GL_FLAT); glEnable(GL_FOG); glFogi(GL_FOG_MODE, GL_LINEAR); glFogf(GL_FOG_START, 0); glFogf(GL_FOG_END, 1);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    long n = 0, ok[6] = {0};
    const char *names[6] = {"fc*(1-f) + c*f (separate)", "fma(c, f, fc*(1-f))", "fma(fc, 1-f, c*f)", "fc + f*(c-fc)", "fma(f, c-fc, fc)", "c*f + fc*(1-f) order-swapped sum"};
    for (int it = 0; it < 20; it++) {
        float fcol[4] = {rf(), rf(), rf(), 1}; glFogfv(GL_FOG_COLOR, fcol);
        float col[256][4], fogc[256];
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_QUADS);
        for (int q = 0; q < 256; q++) {
            for (int c = 0; c < 4; c++) col[q][c] = rf();
            fogc[q] = rf();
            float x = (q % 16) * 4, y = (q / 16) * 4;
            for (int v = 0; v < 4; v++) { glColor4fv(col[q]); glFogCoordf(fogc[q]); glVertex2f(x + (v == 1 || v == 2) * 4, y + (v >= 2) * 4); }
        }
        glEnd(); glFinish();
        for (int q = 0; q < 256; q++) {
            float *p = pxf((q % 16) * 4 + 1, (q / 16) * 4 + 1);
            float f = fogc[q] * -1.0f + 1.0f; f = fminf(fmaxf(f, 0), 1); float omf = 1.0f - f;
            for (int c = 0; c < 3; c++) {
                float h[6] = {fcol[c] * omf + col[q][c] * f, fmaf(col[q][c], f, fcol[c] * omf), fmaf(fcol[c], omf, col[q][c] * f),
                              fcol[c] + f * (col[q][c] - fcol[c]), fmaf(f, col[q][c] - fcol[c], fcol[c]), col[q][c] * f + fcol[c] * omf};
                n++;
                for (int k = 0; k < 6; k++) ok[k] += p[c] == h[k];
            }
        }
    }
    printf("%ld channels (GL_FLOAT colour buffer)\n", n);
    for (int k = 0; k < 6; k++) printf("  %-36s %ld exact\n", names[k], ok[k]);
    fflush(stdout); return 0;
}
