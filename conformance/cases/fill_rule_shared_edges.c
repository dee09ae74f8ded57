/* clause: GL 2.1 §3.5.1 shared edges are hit exactly once; mesa-behaviour.md §4.2 tie rule */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor4f(0.25f, 0.25f, 0.25f, 0.25f);
    /* fan of 16 triangles around a pixel centre: every edge passes through the centre pixel */
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 16; i++) {
        float a0 = i * 0.39269908f, a1 = (i + 1) * 0.39269908f;
        glVertex2f(32.5f, 32.5f);
        glVertex2f(32.5f + 28 * cosf(a0), 32.5f + 28 * sinf(a0));
        glVertex2f(32.5f + 28 * cosf(a1), 32.5f + 28 * sinf(a1));
    }
    glEnd();
    GLubyte *px = malloc(64 * 64 * 4);
    glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, px);
    int hist[5] = {0};
    for (int i = 0; i < 64 * 64; i++) {
        int n = (px[4 * i] + 32) / 64;
        hist[n > 4 ? 4 : n]++;
    }
    printf("pixels hit 0/1/2/3/4+ times: %d %d %d %d %d\n", hist[0], hist[1], hist[2], hist[3], hist[4]);
    free(px);
    return case_finish();
}
