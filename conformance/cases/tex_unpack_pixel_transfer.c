/* clause: GL 1.5 §3.8.1 glTexImage applies the pixel transfer operations of §3.6.5: RED/GREEN scale and bias, then GL_MAP_COLOR with a 4-entry A-to-A map; the stored texels show the result */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    GLubyte *src = tx_random_rgba(4, 4, 1, 77);
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    glPixelTransferf(GL_RED_SCALE, 0.5f); glPixelTransferf(GL_GREEN_BIAS, 0.25f); glPixelTransferf(GL_BLUE_SCALE, -1.0f);
    glPixelTransferf(GL_BLUE_BIAS, 1.0f);
    GLfloat amap[4] = {1.0f, 0.1f, 0.6f, 0.3f};
    glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 4, amap);
    glPixelTransferi(GL_MAP_COLOR, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, src);
    glPixelTransferi(GL_MAP_COLOR, 0);
    glPixelTransferf(GL_RED_SCALE, 1); glPixelTransferf(GL_GREEN_BIAS, 0); glPixelTransferf(GL_BLUE_SCALE, 1); glPixelTransferf(GL_BLUE_BIAS, 0);
    GLubyte back[64];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    for (int i = 0; i < 16; i += 3) printf("texel %d: in %u %u %u %u stored %u %u %u %u\n", i, src[i * 4], src[i * 4 + 1], src[i * 4 + 2], src[i * 4 + 3], back[i * 4], back[i * 4 + 1], back[i * 4 + 2], back[i * 4 + 3]);
    tx_err("upload");
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    tx_filter(GL_NEAREST, GL_NEAREST);
    tx_quad(0, 0, 32, 32, 0, 0, 1, 1);
    free(src);
    return case_finish();
}
