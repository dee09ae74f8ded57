/* clause: GL 2.1 §3.6.4, §3.7 pixel-rectangle and bitmap fragments are textured and fogged: Mesa's st textures them with each unit's CURRENT texture coordinates (not the raster position's; no texture matrix; divided by q) and fogs them with fog coordinate 0; docs/mesa-findings.md "Pixel path" */
#define GL_GLEXT_PROTOTYPES
#include "case.h"
#include <GL/glext.h>
static void px(const char *w, int x, int y) { GLubyte p[4]; glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p); printf("%-40s %3d %3d %3d %3d\n", w, p[0], p[1], p[2], p[3]); }
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    glMatrixMode(GL_PROJECTION); glOrtho(0, 16, 0, 16, -1, 1); glMatrixMode(GL_MODELVIEW);
    GLubyte tex[4*4] = {255,0,0,255, 0,255,0,255, 0,0,255,255, 255,255,255,255}; /* (0,0) red (1,0) green (0,1) blue (1,1) white */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    GLubyte grey[4] = {200, 200, 200, 255};
    GLubyte bits[1] = {0x80};
    /* raster texcoord = green texel, then current = blue */
    glTexCoord2f(0.75f, 0.25f); glRasterPos2i(1, 1); glTexCoord2f(0.25f, 0.75f);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, grey); px("drawpixels raster=green current=blue", 1, 1);
    glColor3f(1,1,1); glTexCoord2f(0.75f, 0.25f); glRasterPos2i(3, 1); glTexCoord2f(0.25f, 0.75f);
    glBitmap(1, 1, 0, 0, 0, 0, bits); px("bitmap raster=green current=blue", 3, 1);
    /* texture matrix: translate by 0.5 in s at raster pos time, identity at draw */
    glMatrixMode(GL_TEXTURE); glLoadIdentity(); glTranslatef(0.5f, 0, 0); glMatrixMode(GL_MODELVIEW);
    glTexCoord2f(0.25f, 0.25f); glRasterPos2i(5, 1);
    glMatrixMode(GL_TEXTURE); glLoadIdentity(); glMatrixMode(GL_MODELVIEW);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, grey); px("drawpixels tc .25 texmat +.5 at rasterpos", 5, 1);
    glMatrixMode(GL_TEXTURE); glLoadIdentity(); glTranslatef(0.5f, 0, 0); glMatrixMode(GL_MODELVIEW);
    glTexCoord2f(0.25f, 0.25f); glRasterPos2i(7, 1);
    glMatrixMode(GL_TEXTURE); glLoadIdentity(); glMatrixMode(GL_MODELVIEW);
    glBitmap(1, 1, 0, 0, 0, 0, bits); px("bitmap tc .25 texmat +.5 at rasterpos", 7, 1);
    /* texture matrix at draw time only */
    glTexCoord2f(0.25f, 0.25f); glRasterPos2i(9, 1);
    glMatrixMode(GL_TEXTURE); glLoadIdentity(); glTranslatef(0.5f, 0, 0); glMatrixMode(GL_MODELVIEW);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, grey); px("drawpixels tc .25 texmat +.5 at draw", 9, 1);
    glBitmap(1, 1, 0, 0, 0, 0, bits); px("bitmap tc .25 texmat +.5 at draw (x 9)", 9, 1);
    glMatrixMode(GL_TEXTURE); glLoadIdentity(); glMatrixMode(GL_MODELVIEW);
    /* q: raster texcoord with q=2 */
    glTexCoord4f(1.5f, 0.5f, 0.0f, 2.0f); glRasterPos2i(11, 1);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, grey); px("drawpixels tc (1.5,.5,0,2)", 11, 1);
    /* env modes: DECAL, then fog */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glTexCoord2f(0.75f, 0.25f); glRasterPos2i(13, 1);
    GLubyte dark[4] = {20, 40, 60, 255};
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, dark); px("drawpixels ADD green", 13, 1);
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_FOG); glFogi(GL_FOG_MODE, GL_LINEAR); glFogf(GL_FOG_START, 0); glFogf(GL_FOG_END, 2);
    GLfloat fc[4] = {0, 0, 1, 1}; glFogfv(GL_FOG_COLOR, fc);
    glTranslatef(0, 0, -0.5f); glRasterPos2i(1, 3); glLoadIdentity();
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, grey); px("drawpixels fog linear 0..2, eye z -.5", 1, 3);
    glBitmap(1, 1, 0, 0, 0, 0, bits); px("bitmap fog linear 0..2, eye z -.5", 1, 3);
    glFogCoordf(1.5f); glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD); glRasterPos2i(3, 3);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, grey); px("drawpixels fogcoord 1.5", 3, 3);
    /* fog coordinate 0 with LINEAR fog from -1 to 1: half fogged if fog applies */
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH); glFogf(GL_FOG_START, -1); glFogf(GL_FOG_END, 1);
    glTranslatef(0, 0, -0.75f); glRasterPos2i(5, 3); glLoadIdentity();
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, grey); px("drawpixels fog linear -1..1", 5, 3);
    glBitmap(1, 1, 0, 0, 0, 0, bits); px("bitmap fog linear -1..1", 5, 3);
    return case_finish();
}
