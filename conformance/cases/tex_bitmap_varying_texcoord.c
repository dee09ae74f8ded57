/* clause: GL 1.5 §3.7/§3.8 glBitmap with a non-identity texture matrix (or texgen): Mesa's fixed-function fragment program then reads unit 0's coordinates as a varying, which the bitmap's pass-through vertex shader fills with the bitmap cache's own coordinates (s = x/512, t = y/32); docs/mesa-findings.md "Textured pixel rectangles" */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 40);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    tx_new_random_tex(GL_RGBA, 1801); tx_filter(GL_NEAREST, GL_NEAREST); glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glMatrixMode(GL_TEXTURE); glTranslatef(0.375f, 0.25f, 0); glMatrixMode(GL_MODELVIEW);
    GLubyte bm[32 * 4];
    memset(bm, 0xff, sizeof bm);
    glTexCoord2f(0.55f, 0.8f);
    glRasterPos2f(4, 4);
    glBitmap(32, 32, 0, 0, 0, 0, bm);
    return case_finish();
}
