/* Which texture coordinates glBitmap/glDrawPixels fragments sample on Mesa llvmpipe.
 * cc -O1 -I conformance/cases p_texcoord.c -lOSMesa -lGLU -lGL -lm -o p_texcoord && GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=0 ./p_texcoord */
#include "tex.h"
static void show(const char *what, int x0, int y0, int w, int h) {
    printf("%s:\n", what);
    for (int y = y0 + h - 1; y >= y0; y -= (h > 4 ? h / 4 : 1)) {
        printf("  y=%2d", y);
        for (int x = x0; x < x0 + w; x += (w > 6 ? w / 6 : 1)) {
            GLubyte p[4]; glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
            printf(" (%d,%d)", p[0] / 16, p[1] / 16);
        }
        printf("\n");
    }
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    GLubyte tex[16 * 16 * 4];
    for (int y = 0; y < 16; y++) for (int x = 0; x < 16; x++) { GLubyte *q = tex + (y * 16 + x) * 4; q[0] = x * 16 + 8; q[1] = y * 16 + 8; q[2] = 0; q[3] = 255; }
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    tx_filter(GL_NEAREST, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE); glEnable(GL_TEXTURE_2D);
    GLubyte bm[32 * 4]; memset(bm, 0xff, sizeof bm);
    GLubyte img[32 * 32 * 4]; memset(img, 200, sizeof img);
    int mode = argc > 2 ? atoi(argv[2]) : 0;
    const char *names[] = {"plain", "texmat", "texgen", "after glBegin texcoord draw", "texmat identity-pushed"};
    for (int m = 0; m < 5; m++) {
        glClear(GL_COLOR_BUFFER_BIT);
        glMatrixMode(GL_TEXTURE); glLoadIdentity(); if (m == 1) glTranslatef(0.25f, 0.125f, 0); glMatrixMode(GL_MODELVIEW);
        if (m == 2) { glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR); glEnable(GL_TEXTURE_GEN_S); } else glDisable(GL_TEXTURE_GEN_S);
        if (m == 3) { glBegin(GL_POINTS); glTexCoord2f(0.9f, 0.9f); glVertex2f(-5, -5); glEnd(); }
        glTexCoord2f(0.3f, 0.6f);
        glRasterPos2f(2, 2);
        glTexCoord2f(0.55f, 0.8f);
        glBitmap(32, 32, 0, 0, 0, 0, bm);
        glRasterPos2f(34, 2);
        glTexCoord2f(0.55f, 0.8f);
        glDrawPixels(24, 24, GL_RGBA, GL_UNSIGNED_BYTE, img);
        char b[100]; snprintf(b, sizeof b, "%s bitmap 32x32 (tc at rasterpos 0.3,0.6; current 0.55,0.8)", names[m]); show(b, 2, 2, 32, 32);
        snprintf(b, sizeof b, "%s drawpixels 24x24", names[m]); show(b, 34, 2, 24, 24);
    }
    (void)mode;
    return case_finish();
}
