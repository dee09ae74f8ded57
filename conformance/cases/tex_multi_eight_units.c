/* clause: GL 1.3 §3.8.15 all eight texture units of llvmpipe enabled at once, each a small LUMINANCE_ALPHA or RGB texture with MODULATE/ADD, texture coordinates from glMultiTexCoord4f (q varies per unit); /work/probes/texenv-fog/FINDINGS.md §2 */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    for (int u = 0; u < 8; u++) {
        glActiveTexture(GL_TEXTURE0 + u);
        tx_new_random_tex(u & 1 ? GL_LUMINANCE_ALPHA : GL_RGB, 500 + u);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, u == 0 ? GL_REPLACE : (u & 2 ? GL_ADD : GL_MODULATE));
        glEnable(GL_TEXTURE_2D);
    }
    static const float vx[4] = {1, 63, 63, 1}, vy[4] = {1, 1, 63, 63};
    glBegin(GL_QUADS);
    for (int v = 0; v < 4; v++) {
        for (int u = 0; u < 8; u++) {
            float q = 1.0f + 0.25f * ((u + v) & 3);
            glMultiTexCoord4f(GL_TEXTURE0 + u, q * (0.013f + (v == 1 || v == 2) * (1.0f + 0.3f * u)), q * (0.021f + (v >= 2) * (1.0f + 0.2f * u)), 0, q);
        }
        glVertex2f(vx[v], vy[v]);
    }
    glEnd();
    return case_finish();
}
