/* clause: GL 1.5 §3.7/§3.8/§3.10 glBitmap fragments: the current texcoords (set after glRasterPos, not the raster ones) of two units (MODULATE then ADD), LINEAR fog at fog coordinate 0; glCopyPixels fragments textured with the current texcoord; docs/mesa-findings.md "Textured pixel rectangles", /work/probes/pixel-path/FINDINGS.md §2-§3 */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    GLubyte *img = tx_gradient(20, 20);
    glWindowPos2i(40, 6); glDrawPixels(20, 20, GL_RGBA, GL_UNSIGNED_BYTE, img);
    free(img);
    glActiveTexture(GL_TEXTURE0); tx_new_random_tex(GL_RGBA, 1701); tx_filter(GL_NEAREST, GL_NEAREST); glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glActiveTexture(GL_TEXTURE1); tx_new_random_tex(GL_LUMINANCE, 1702); tx_filter(GL_NEAREST, GL_NEAREST); glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glActiveTexture(GL_TEXTURE0);
    glEnable(GL_FOG); glFogi(GL_FOG_MODE, GL_LINEAR); glFogf(GL_FOG_START, -10); glFogf(GL_FOG_END, 10);
    GLfloat fc[4] = {0, 0, 1, 1}; glFogfv(GL_FOG_COLOR, fc);
    GLubyte bm[20 * 3];
    for (int i = 0; i < 60; i++) bm[i] = (GLubyte)(0x5A ^ (i * 29));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glColor3f(0.9f, 0.8f, 0.3f);
    glTexCoord2f(0.9f, 0.9f); glMultiTexCoord2f(GL_TEXTURE1, 0.3f, 0.1f);
    glRasterPos2f(2, 2);
    glTexCoord2f(0.1f, 0.3f); glMultiTexCoord2f(GL_TEXTURE1, 0.6f, 0.8f); /* after glRasterPos: these are used */
    glBitmap(20, 20, 0, 0, 0, 0, bm);
    glDisable(GL_FOG);
    glTexCoord2f(0.55f, 0.05f);
    glWindowPos2i(22, 2);
    glCopyPixels(40, 6, 16, 16, GL_COLOR);
    return case_finish();
}
