/* clause: GL 2.1 §3.7 bitmap text as freeglut 3.4 draws it (fg_font.c glutBitmapCharacter/glutBitmapString: PushClientAttrib(CLIENT_PIXEL_STORE_BIT), six glPixelStorei, glBitmap(w, Height, xorig, yorig, w, 0, face+1), a NULL glBitmap for '\n', PopClientAttrib) with this case's own glyph table in freeglut's layout, and the glXUseXFont-style list-per-glyph pattern (glListBase + glCallLists); docs/mesa-findings.md "Pixel path" §2 */
#include "pixel.h"
#define HEIGHT 11
/* Glyph table in freeglut's SFG_Font layout: glyph[0] = width, then HEIGHT rows bottom-up of ceil(width/8) bytes. */
static GLubyte glyphs[128][1 + HEIGHT * 2];
static const GLubyte *chars[128];
static const float xorig = 0, yorig = 3;
static void make_font(void) {
    for (int c = 1; c < 128; c++) {
        GLubyte *g = glyphs[c];
        int w = c == ' ' ? 4 : 4 + (c * 7) % 7;   /* 4..10 pixels */
        int bpr = (w + 7) / 8;
        g[0] = (GLubyte)w;
        uint32_t h = 2166136261u ^ (uint32_t)c;
        for (int r = 0; r < HEIGHT; r++) {
            h = (h ^ (uint32_t)r) * 16777619u;
            uint32_t bits = c == ' ' || r < 1 || r > 9 ? 0 : (h >> 7) & ((1u << (w - 1)) - 1);
            bits <<= 16 - w + 1; /* msb first within a 16-bit row, one blank column at the right */
            g[1 + r * bpr] = (GLubyte)(bits >> 8);
            if (bpr > 1) g[2 + r * bpr] = (GLubyte)bits;
        }
        chars[c] = g;
    }
}
static void hostile_unpack(void) {
    glPixelStorei(GL_UNPACK_SWAP_BYTES, 1); glPixelStorei(GL_UNPACK_LSB_FIRST, 1); glPixelStorei(GL_UNPACK_ROW_LENGTH, 3);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2); glPixelStorei(GL_UNPACK_SKIP_PIXELS, 5); glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
}
static void glut_state(void) {
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE); glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE); glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0); glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0); glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
}
static void bitmap_character(int c) {
    if (c < 1 || c >= 128) return;
    const GLubyte *face = chars[c];
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glut_state();
    glBitmap(face[0], HEIGHT, xorig, yorig, (float)face[0], 0.0, face + 1);
    glPopClientAttrib();
}
static void bitmap_string(const char *s) {
    float x = 0.0f; unsigned char c;
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glut_state();
    while ((c = (unsigned char)*s++))
        if (c == '\n') { glBitmap(0, 0, 0, 0, -x, (float)-HEIGHT, NULL); x = 0.0f; }
        else { const GLubyte *face = chars[c]; glBitmap(face[0], HEIGHT, xorig, yorig, (float)face[0], 0.0, face + 1); x += (float)face[0]; }
    glPopClientAttrib();
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 160, 96);
    px_ortho();
    glClearColor(0.1f, 0.1f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT);
    make_font();
    hostile_unpack();
    glColor3f(1, 1, 0); glRasterPos2i(4, 80);
    for (const char *p = "glutBitmapCharacter: Hello, GL!"; *p; p++) bitmap_character(*p);
    px_print_raster("after the characters");
    glColor3f(0, 1, 0.5f); glRasterPos2f(4.5f, 66.25f);
    bitmap_string("glutBitmapString\nsecond line, {}[]\n  third ~ line");
    px_print_raster("after the string");
    GLint v[6]; glGetIntegerv(GL_UNPACK_SWAP_BYTES, &v[0]); glGetIntegerv(GL_UNPACK_LSB_FIRST, &v[1]); glGetIntegerv(GL_UNPACK_ROW_LENGTH, &v[2]);
    glGetIntegerv(GL_UNPACK_SKIP_ROWS, &v[3]); glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &v[4]); glGetIntegerv(GL_UNPACK_ALIGNMENT, &v[5]);
    printf("unpack state restored: %d %d %d %d %d %d\n", v[0], v[1], v[2], v[3], v[4], v[5]);
    /* One display list per glyph, compiled under the glut state, called with glCallLists. */
    GLuint base = glGenLists(128);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT); glut_state();
    for (int c = 1; c < 128; c++) { glNewList(base + c, GL_COMPILE); glBitmap(chars[c][0], HEIGHT, xorig, yorig, (float)chars[c][0], 0, chars[c] + 1); glEndList(); }
    glPopClientAttrib();
    glListBase(base);
    const char *msg = "display lists: 0123456789 ABCxyz";
    glColor3f(1, 0.5f, 0.5f); glRasterPos2i(4, 30); glCallLists((GLsizei)strlen(msg), GL_UNSIGNED_BYTE, msg);
    glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA); glColor4f(1, 1, 1, 0.5f);
    glRasterPos2i(6, 28); glCallLists((GLsizei)strlen(msg), GL_UNSIGNED_BYTE, msg); glDisable(GL_BLEND);
    glColor3f(0.6f, 0.8f, 1); glRasterPos2i(150, 10); bitmap_string("clipped at the right edge");
    glRasterPos2i(-20, 10); glColor3f(1, 1, 1); bitmap_string("starts outside?");
    px_print_raster("after the invalid start");
    glWindowPos2i(-20, 2); bitmap_string("WindowPos left of the window");
    px_print_raster("after WindowPos text");
    px_err("text");
    px_hash("window", GL_RGBA, 0, 0, 160, 96);
    return case_finish();
}
