/* clause: GL 2.1 §5.3 feedback of pixel operations and glPassThrough: BITMAP, DRAW_PIXEL and COPY_PIXEL tokens carry the raster position, colour and texture coordinates (texture matrix applied at glRasterPos), an invalid raster position writes nothing, glBitmap still moves the position, glRasterPos itself writes nothing; docs/mesa-findings.md "Pixel path" §10 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 48);
    px_ortho();
    glMatrixMode(GL_TEXTURE); glTranslatef(0.25f, 0.5f, 0); glMatrixMode(GL_MODELVIEW);
    GLubyte img[16] = {0};
    GLenum types[] = {GL_2D, GL_3D_COLOR, GL_4D_COLOR_TEXTURE};
    for (int t = 0; t < 3; t++) {
        px_feedback(types[t]);
        glColor4f(0.1f, 0.2f, 0.3f, 0.4f); glTexCoord4f(0.5f, 0.6f, 0.7f, 0.8f); glRasterPos3f(10.5f, 20.25f, 0.5f);
        glBitmap(8, 8, 1, 2, 5.5f, -1, img);
        glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glCopyPixels(0, 0, 4, 4, GL_COLOR); glCopyPixels(0, 0, 4, 4, GL_DEPTH);
        glPassThrough(3.25f);
        glBitmap(0, 0, 0, 0, 1, 1, NULL);
        glWindowPos2f(3, 4); glBitmap(1, 1, 0, 0, 0, 0, img);
        glRasterPos3f(0, 0, 5); glBitmap(1, 1, 0, 0, 0, 0, img); glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, img); glCopyPixels(0, 0, 1, 1, GL_COLOR);
        glPassThrough(-1);
        char b[32]; snprintf(b, sizeof b, "type %d", t); px_fb_dump(b, glRenderMode(GL_RENDER));
        px_print_raster("  after");
    }
    px_feedback(GL_3D);
    glDrawPixels(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, img); px_err("DrawPixels -1 in feedback");
    glDrawPixels(1, 1, 0x1234, GL_UNSIGNED_BYTE, img); px_err("DrawPixels bad format in feedback");
    glRasterPos2i(1, 1); glDrawPixels(0, 0, GL_RGBA, GL_UNSIGNED_BYTE, img); px_err("DrawPixels 0x0 in feedback");
    glCopyPixels(0, 0, 0, 0, GL_COLOR); px_err("CopyPixels 0x0 in feedback");
    glBitmap(0, 0, 0, 0, 0, 0, NULL);
    px_fb_dump("zero sizes", glRenderMode(GL_RENDER));
    return case_finish();
}
