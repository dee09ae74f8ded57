/* run: gcc -O1 -o p_font p_font.c -lOSMesa -lGL -lm && LP_NUM_THREADS=0 ./p_font > p_font.out 2>&1
 * freeglut-style bitmap text on llvmpipe: glyphs copied from freeglut 3.4.0 src/fg_font_data.c
 * (Debian source package freeglut 3.4.0-1; layout: byte 0 = advance width, then Height rows bottom-up,
 * ceil(width/8) bytes per row), drawn with freeglut's exact call sequence from src/fg_font.c
 * glutBitmapCharacter (lines 118-143) and glutBitmapString (lines 171-215).  Output compared with
 * pixel_model.h's glBitmap model. */
#include "pp.h"
#include "pixel_model.h"
typedef struct { const char *Name; int Quantity, Height; const GLubyte **Characters; float xorig, yorig; } SFG_Font;
/* fg_font_data.c lines 108, 140, 141, 178, 181, 201 (fgFontFixed8x13: Height 14, xorig 0, yorig 3, line 353) */
static const GLubyte F8_033[] = {8, 0, 0, 0, 16, 0, 16, 16, 16, 16, 16, 16, 16, 0, 0};
static const GLubyte F8_065[] = {8, 0, 0, 0, 66, 66, 66, 126, 66, 66, 66, 36, 24, 0, 0};
static const GLubyte F8_066[] = {8, 0, 0, 0, 252, 66, 66, 66, 124, 66, 66, 66, 252, 0, 0};
static const GLubyte F8_103[] = {8, 0, 60, 66, 60, 64, 56, 68, 68, 58, 0, 0, 0, 0, 0};
static const GLubyte F8_106[] = {8, 0, 56, 68, 68, 4, 4, 4, 4, 12, 0, 4, 0, 0, 0};
static const GLubyte F8_126[] = {8, 0, 0, 0, 0, 0, 0, 0, 0, 0, 72, 84, 36, 0, 0};
static const GLubyte F8_blank[] = {8, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
/* lines 419, 420, 458 (fgFontFixed9x15: Height 16, xorig 0, yorig 4, line 633) */
static const GLubyte F9_064[] = {9, 0, 0, 0, 0, 0, 0, 0, 0, 62, 0, 64, 0, 64, 0, 77, 0, 83, 0, 81, 0, 79, 0, 65, 0, 65, 0, 62, 0, 0, 0, 0, 0};
static const GLubyte F9_065[] = {9, 0, 0, 0, 0, 0, 0, 0, 0, 65, 0, 65, 0, 65, 0, 127, 0, 65, 0, 65, 0, 65, 0, 34, 0, 20, 0, 8, 0, 0, 0, 0, 0};
static const GLubyte F9_103[] = {9, 0, 0, 62, 0, 65, 0, 65, 0, 62, 0, 64, 0, 60, 0, 66, 0, 66, 0, 66, 0, 61, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
static const GLubyte F9_blank[] = {9, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
static const GLubyte *map8[256], *map9[256];
static SFG_Font font8 = {"fixed8x13", 256, 14, map8, 0, 3}, font9 = {"fixed9x15", 256, 16, map9, 0, 4};

/* model state mirrors the raster position */
static float mrx, mry; static unsigned char expect[128 * 64];
static void model_bitmap(int w, int h, float xo, float yo, float xm, float ym, const GLubyte *bits) {
    Unpack u = {0, 0, 0, 0, 0, 1};
    int bx, by; pm_bitmap_origin(mrx, mry, xo, yo, &bx, &by);
    if (bits && w > 0 && h > 0)
        for (int r = 0; r < h; r++) for (int c = 0; c < w; c++)
            if (pm_bitmap_bit(bits, w, &u, c, r)) { int X = bx + c, Y = by + r; if (X >= 0 && Y >= 0 && X < 128 && Y < 64) expect[Y * 128 + X] = 1; }
    pm_bitmap_advance(&mrx, &mry, xm, ym);
}
/* freeglut 3.4.0 glutBitmapCharacter, GL_VERSION_1_1 branch */
static void glutBitmapCharacter(SFG_Font *font, int character) {
    const GLubyte *face;
    if (!(character >= 1 && character < 256)) return;
    face = font->Characters[character];
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBitmap(face[0], font->Height, font->xorig, font->yorig, (float)(face[0]), 0.0, (face + 1));
    glPopClientAttrib();
    model_bitmap(face[0], font->Height, font->xorig, font->yorig, (float)face[0], 0.0f, face + 1);
}
/* freeglut 3.4.0 glutBitmapString */
static void glutBitmapString(SFG_Font *font, const unsigned char *string) {
    unsigned char c; float x = 0.0f;
    if (!string || !*string) return;
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    while ((c = *string++)) {
        if (c == '\n') { glBitmap(0, 0, 0, 0, -x, (float)-font->Height, NULL); model_bitmap(0, 0, 0, 0, -x, (float)-font->Height, NULL); x = 0.0f; }
        else {
            const GLubyte *face = font->Characters[c];
            glBitmap(face[0], font->Height, font->xorig, font->yorig, (float)(face[0]), 0.0, (face + 1));
            model_bitmap(face[0], font->Height, font->xorig, font->yorig, (float)face[0], 0.0f, face + 1);
            x += (float)(face[0]);
        }
    }
    glPopClientAttrib();
}
int main(void) {
    for (int i = 0; i < 256; i++) { map8[i] = F8_blank; map9[i] = F9_blank; }
    map8['!'] = F8_033; map8['A'] = F8_065; map8['B'] = F8_066; map8['g'] = F8_103; map8['j'] = F8_106; map8['~'] = F8_126;
    map9['@'] = F9_064; map9['A'] = F9_065; map9['g'] = F9_103;
    ctx_open(128, 64);
    glClearColor(0, 0, 0, 0); glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 128, 0, 64, -1, 1); glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    /* hostile unpack state that freeglut must isolate */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8); glPixelStorei(GL_UNPACK_LSB_FIRST, 1); glPixelStorei(GL_UNPACK_ROW_LENGTH, 5); glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
    glColor3f(1, 1, 1);
    glRasterPos2i(4, 46); mrx = 4; mry = 46;
    glutBitmapString(&font8, (const unsigned char *)"AB!gj~\nBAg");
    glColor3f(1, 1, 1);
    glRasterPos2f(60.5f, 40.25f); mrx = 60.5f; mry = 40.25f;
    glutBitmapCharacter(&font9, 'A'); glutBitmapCharacter(&font9, '@'); glutBitmapCharacter(&font9, 'g');
    glRasterPos2f(99.99995f, 6.0f); { float p[4]; glGetFloatv(GL_CURRENT_RASTER_POSITION, p); mrx = p[0]; mry = p[1]; }
    glutBitmapCharacter(&font8, 'j'); glutBitmapCharacter(&font8, 'A');
    float rp[4]; glGetFloatv(GL_CURRENT_RASTER_POSITION, rp);
    GLint a, l, rl, sp; glGetIntegerv(GL_UNPACK_ALIGNMENT, &a); glGetIntegerv(GL_UNPACK_LSB_FIRST, &l); glGetIntegerv(GL_UNPACK_ROW_LENGTH, &rl); glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &sp);
    static unsigned char fb[128 * 64 * 4]; glReadPixels(0, 0, 128, 64, GL_RGBA, GL_UNSIGNED_BYTE, fb);
    int bad = 0, lit = 0; uint32_t h = 2166136261u;
    for (int i = 0; i < 128 * 64; i++) { int g = fb[i * 4] == 255; lit += g; if (g != expect[i]) bad++; for (int k = 0; k < 4; k++) { h ^= fb[i * 4 + k]; h *= 16777619u; } }
    printf("freeglut-style text (8x13: \"AB!gj~\\nBAg\" at RasterPos2i(4,46); 9x15: 'A','@','g' at RasterPos2f(60.5,40.25); 8x13 'j','A' at (99.99995,6)):\n");
    for (int y = 63; y >= 0; y--) { int any = 0; for (int x = 0; x < 128; x++) any |= fb[(y * 128 + x) * 4] != 0; if (!any) continue;
        printf("y=%2d ", y); for (int x = 0; x < 128; x++) putchar(fb[(y * 128 + x) * 4] ? '#' : '.'); putchar('\n'); }
    printf("lit pixels %d, pixels differing from the glBitmap model %d, FNV-1a of RGBA framebuffer %08x\n", lit, bad, h);
    printf("final raster position (%.7g, %.7g) [model (%.7g, %.7g)]; unpack state after: ALIGNMENT %d LSB_FIRST %d ROW_LENGTH %d SKIP_PIXELS %d (restored by PopClientAttrib)\n",
           rp[0], rp[1], mrx, mry, a, l, rl, sp);
    ctx_close();
    return 0;
}
