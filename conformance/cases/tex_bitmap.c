/* clause: GL 1.5 §3.7/§3.8 glBitmap fragments take the raster colour and the raster position's texture coordinates and are textured (MODULATE, REPLACE); /work/probes/pixel-path */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    tx_new_random_tex(GL_RGBA, 1401); tx_filter(GL_NEAREST, GL_NEAREST); glEnable(GL_TEXTURE_2D);
    GLubyte bm[24 * 3];
    for (int i = 0; i < 72; i++) bm[i] = (GLubyte)(0xA5 ^ (i * 37));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glColor3f(0.9f, 0.6f, 0.3f); glTexCoord2f(0.7f, 0.2f); glRasterPos2f(2, 2);
    glBitmap(24, 24, 0, 0, 30, 0, bm);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glTexCoord2f(0.1f, 0.9f); glRasterPos2f(34, 4);
    glBitmap(24, 24, 0, 0, 0, 0, bm);
    return case_finish();
}
