/* clause: GL 1.5 §3.6.4/§3.8 glDrawPixels fragments are textured with the current raster position's texture coordinates (one texel for the whole image), MODULATE and ADD; /work/probes/pixel-path */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    tx_new_random_tex(GL_RGBA, 1301); tx_filter(GL_NEAREST, GL_NEAREST); glEnable(GL_TEXTURE_2D);
    GLubyte *img = tx_gradient(24, 24);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glTexCoord2f(0.3f, 0.6f); glRasterPos2f(2, 3);
    GLfloat rt[4]; glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, rt); case_print4f("raster texcoords", rt);
    glDrawPixels(24, 24, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glMatrixMode(GL_TEXTURE); glTranslatef(0.25f, 0.125f, 0); glMatrixMode(GL_MODELVIEW);
    glTexCoord2f(0.8f, 0.1f); glRasterPos2f(34, 3);
    glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, rt); case_print4f("raster texcoords through texture matrix", rt);
    glDrawPixels(24, 24, GL_RGBA, GL_UNSIGNED_BYTE, img);
    free(img);
    return case_finish();
}
