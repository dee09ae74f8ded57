/* clause: GL 2.1 §3.6.4 glDrawPixels of every colour format with GL_UNSIGNED_BYTE (table 3.15: missing components 0, alpha 1, luminance to R,G,B), incl. GL_BGR, GL_BGRA, GL_ABGR_EXT, GL_RG; docs/mesa-findings.md "Pixel path" §3 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 64);
    px_ortho(); px_clear();
    static const GLenum fmts[] = {GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, 0x8000 /* GL_ABGR_EXT */, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                                  GL_ALPHA, GL_RED, GL_GREEN, GL_BLUE, 0x8227 /* GL_RG */};
    static const int comps[] = {4, 3, 4, 3, 4, 1, 2, 1, 1, 1, 1, 2};
    static const char *names[] = {"RGBA", "RGB", "BGRA", "BGR", "ABGR", "LUMINANCE", "LUMINANCE_ALPHA", "ALPHA", "RED", "GREEN", "BLUE", "RG"};
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int f = 0; f < 12; f++) {
        GLubyte img[7 * 5 * 4];
        px_fill(img, sizeof img);
        int x = 2 + (f % 6) * 15, y = 4 + (f / 6) * 30;
        glRasterPos2i(x, y);
        glDrawPixels(7, 5, fmts[f], GL_UNSIGNED_BYTE, img);
        px_err(names[f]);
        GLubyte p[4]; px_rgba(x + 3, y + 2, p);
        const GLubyte *t = img + (2 * 7 + 3) * comps[f];
        printf("  texel");
        for (int k = 0; k < comps[f]; k++) printf(" %u", t[k]);
        printf(" -> %u %u %u %u\n", p[0], p[1], p[2], p[3]);
    }
    px_hash("window", GL_RGBA, 0, 0, 96, 64);
    return case_finish();
}
