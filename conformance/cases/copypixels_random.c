/* clause: GL 2.1 §4.3.3 150 random glCopyPixels(GL_COLOR/DEPTH/STENCIL): source and destination rectangles partly outside, overlapping, zoom factors, raster positions, scissor, colour mask and blending (blit and quad paths), checked by checksum; docs/mesa-findings.md "Pixel path" §5 */
#include "pixel.h"
#define W 72
#define H 56
static unsigned char img[W * H * 4];
int main(int argc, char **argv) {
    case_begin(argc, argv, W, H);
    px_ortho();
    px_fill(img, sizeof img);
    GLfloat z[W * H]; for (int i = 0; i < W * H; i++) z[i] = px_frand(0, 1);
    GLubyte s[W * H]; px_fill(s, sizeof s);
    float zooms[] = {1, 1, 1, 1, 2, 0.5f, -1, 1.5f, -0.75f};
    GLenum types[] = {GL_COLOR, GL_COLOR, GL_COLOR, GL_DEPTH, GL_STENCIL};
    for (int it = 0; it < 150; it++) {
        glWindowPos2i(0, 0); glPixelZoom(1, 1);
        glEnable(GL_DEPTH_TEST); glDepthFunc(GL_ALWAYS);
        glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, img); glDrawPixels(W, H, GL_DEPTH_COMPONENT, GL_FLOAT, z);
        glDrawPixels(W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
        glDisable(GL_DEPTH_TEST);
        GLenum t = types[px_rand() % 5];
        int sx = (int)(px_rand() % (W + 20)) - 10, sy = (int)(px_rand() % (H + 20)) - 10, w = 1 + px_rand() % 40, h = 1 + px_rand() % 40;
        glPixelZoom(zooms[px_rand() % 9], zooms[px_rand() % 9]);
        int st = px_rand() % 6;
        if (st == 1) { glEnable(GL_SCISSOR_TEST); glScissor(px_rand() % 40, px_rand() % 30, 10 + px_rand() % 40, 10 + px_rand() % 30); }
        if (st == 2) glColorMask(0, 1, 1, 1);
        if (st == 3) { glEnable(GL_BLEND); glBlendFunc(GL_ONE, GL_ONE); }
        if (st == 4 && t == GL_DEPTH) { glEnable(GL_DEPTH_TEST); glDepthFunc(GL_LESS); }
        if (st == 5) glStencilMask(0x0f);
        glColor3f(px_frand(0, 1), px_frand(0, 1), px_frand(0, 1));
        glWindowPos3f(px_frand(-8, W), px_frand(-8, H), px_frand(0, 1));
        glCopyPixels(sx, sy, w, h, t);
        GLenum e = glGetError();
        glDisable(GL_SCISSOR_TEST); glColorMask(1, 1, 1, 1); glDisable(GL_BLEND); glDisable(GL_DEPTH_TEST); glStencilMask(0xff);
        printf("%3d: %s (%d,%d %dx%d) %s", it, t == GL_COLOR ? "COLOR" : t == GL_DEPTH ? "DEPTH" : "STENCIL", sx, sy, w, h, px_err_name(e));
        if (t == GL_COLOR) px_hash("", GL_RGBA, 0, 0, W, H);
        else if (t == GL_DEPTH) { px_hash("", GL_DEPTH_COMPONENT, 0, 0, W, H); px_hash("  colour", GL_RGBA, 0, 0, W, H); }
        else px_hash("", GL_STENCIL_INDEX, 0, 0, W, H);
    }
    return case_finish();
}
