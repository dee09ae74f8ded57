/* run: gcc -O1 -o p_misc p_misc.c -lOSMesa -lGL -lm && LP_NUM_THREADS=0 ./p_misc > p_misc.out 2>&1
 * Fragment attributes of glBitmap / glDrawPixels fragments (texture coordinates, fog, secondary
 * colour), and the DrawPixels image cache ignoring ALIGNMENT changes. */
#include "pp.h"
static char cname(unsigned c) { return c == 0xff0000ff ? 'R' : c == 0xff00ff00 ? 'G' : c == 0xffff0000 ? 'B' : c == 0xff00ffff ? 'Y' : c == 0 ? '.' : '?'; }
int main(void) {
    ctx_open(64, 64);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    GLubyte tex[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255}; /* 2x2: (0,0)R (1,0)G (0,1)B (1,1)Y */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST); glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    static const GLubyte ones[8] = {0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff};
    /* texcoords: A = texcoord when the raster position is set, B = current texcoord at glBitmap time */
    for (int k = 0; k < 3; k++) {
        float A[2] = {0.25f, 0.75f}, B[2] = {0.75f, 0.25f};           /* A -> texel B(blue), B -> texel G */
        glMatrixMode(GL_TEXTURE); glLoadIdentity(); if (k == 2) glTranslatef(0.5f, 0, 0); glMatrixMode(GL_MODELVIEW);
        glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 64, 0, 64, -1, 1); glMatrixMode(GL_MODELVIEW); glLoadIdentity();
        glTexCoord2fv(A);
        if (k == 0) glWindowPos2i(2, 2); else glRasterPos2i(2, 2);
        glTexCoord2fv(B);
        float rt[4]; glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, rt);
        glEnable(GL_TEXTURE_2D); glClearColor(0, 0, 0, 0); glClear(GL_COLOR_BUFFER_BIT);
        glBitmap(8, 8, 0, 0, 0, 0, ones);
        GLubyte img[4 * 4 * 4]; memset(img, 0x80, sizeof img);
        if (k == 0) glWindowPos2i(20, 2); else glRasterPos2i(20, 2);
        glTexCoord2fv(B); glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glFinish(); glDisable(GL_TEXTURE_2D);
        printf("texcoord when raster pos set A=(.25,.75)%s, current texcoord at draw B=(.75,.25)%s: raster texcoords (%.2f,%.2f); Bitmap texel %c, DrawPixels texel %c  [A->B(blue) B->G(green) raster(.75,.75)->Y]\n",
               k == 0 ? " via WindowPos" : " via RasterPos", k == 2 ? ", texture matrix T(.5,0)" : "", rt[0], rt[1], cname(rd32(4, 4)), cname(rd32(21, 3)));
    }
    glMatrixMode(GL_TEXTURE); glLoadIdentity(); glMatrixMode(GL_MODELVIEW); glTexCoord4f(0, 0, 0, 1);
    /* fog: which fog coordinate do bitmap / drawpixels fragments use? LINEAR start -10 end 10 -> f(0) = 0.5 */
    {
        glEnable(GL_FOG); glFogi(GL_FOG_MODE, GL_LINEAR); glFogf(GL_FOG_START, -10); glFogf(GL_FOG_END, 10);
        GLfloat fc[4] = {0, 0, 1, 1}; glFogfv(GL_FOG_COLOR, fc);
        glColor3f(1, 0, 0); glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 64, 0, 64, -100, 100); glMatrixMode(GL_MODELVIEW); glLoadIdentity();
        glClear(GL_COLOR_BUFFER_BIT);
        glRasterPos3f(5, 5, -5); float d; glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &d);
        glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80");
        GLubyte px[4] = {255, 0, 0, 255}; glRasterPos3f(7, 5, -5); glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        glBegin(GL_POINTS); glVertex3f(9.5f, 5.5f, -5); glEnd();
        unsigned char a[4], b[4], c[4]; rd(5, 5, a); rd(7, 5, b); rd(9, 5, c);
        printf("fog LINEAR -10..10, blue fog, red fragments, raster distance %.3f (f would be %.3f): bitmap (%d,%d,%d) drawpixels (%d,%d,%d) point at eye z -5 (%d,%d,%d)\n",
               d, (10 - d) / 20, a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2]);
        glFogi(GL_FOG_MODE, GL_EXP); glFogf(GL_FOG_DENSITY, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
        glRasterPos3f(5, 5, -5); glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80"); glRasterPos3f(7, 5, -5); glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        rd(5, 5, a); rd(7, 5, b); printf("fog EXP density .5: bitmap (%d,%d,%d) drawpixels (%d,%d,%d)  (exp(-.5*5)=%.3f would give R %ld)\n", a[0], a[1], a[2], b[0], b[1], b[2], exp(-2.5), lrint(exp(-2.5) * 255));
        glDisable(GL_FOG);
    }
    /* secondary colour on bitmaps (COLOR_SUM) */
    {
        glEnable(GL_COLOR_SUM); glColor3f(0.5f, 0, 0); glSecondaryColor3f(0, 0.5f, 0); glWindowPos2i(5, 5); glSecondaryColor3f(0, 0, 0.25f); glClear(GL_COLOR_BUFFER_BIT);
        glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80");
        GLubyte px[4] = {255, 0, 0, 255}; glWindowPos2i(7, 5); glSecondaryColor3f(0, 0, 0.25f); glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); glDisable(GL_COLOR_SUM);
        unsigned char a[4], b[4]; rd(5, 5, a); rd(7, 5, b);
        printf("COLOR_SUM, raster colour (.5,0,0), raster secondary (0,.5,0), current secondary (0,0,.25): bitmap pixel (%d,%d,%d); DrawPixels red pixel (%d,%d,%d)\n", a[0], a[1], a[2], b[0], b[1], b[2]);
        glSecondaryColor3f(0, 0, 0);
    }
    /* DrawPixels image cache: same pointer/size/format/type/content, different ALIGNMENT */
    {
        static GLubyte img[64]; for (int i = 0; i < 64; i++) img[i] = (GLubyte)(i * 9 + 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1); glWindowPos2i(0, 10); glDrawPixels(3, 3, GL_RGB, GL_UNSIGNED_BYTE, img);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4); glWindowPos2i(0, 20); glDrawPixels(3, 3, GL_RGB, GL_UNSIGNED_BYTE, img);
        unsigned char a[4], b[4]; rd(0, 11, a); rd(0, 21, b);
        printf("DrawPixels cache: 3x3 RGB drawn with ALIGNMENT 1 then (same pointer) ALIGNMENT 4: row 1 first pixel %d,%d,%d then %d,%d,%d (ALIGNMENT 4 should start at byte 12 = %d)\n",
               a[0], a[1], a[2], b[0], b[1], b[2], img[12]);
        static GLubyte img2[64]; memcpy(img2, img, 64);
        glWindowPos2i(0, 30); glDrawPixels(3, 3, GL_RGB, GL_UNSIGNED_BYTE, img2); rd(0, 31, b);
        printf("  same data at another pointer with ALIGNMENT 4: row 1 first pixel %d,%d,%d\n", b[0], b[1], b[2]);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    }
    ctx_close();
    return 0;
}
