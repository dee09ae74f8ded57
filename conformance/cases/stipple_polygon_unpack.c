/* clause: GL 2.1 §3.5.6, §3.6.1 glPolygonStipple under the unpack state (GL_UNPACK_LSB_FIRST, GL_UNPACK_SKIP_ROWS/PIXELS, GL_UNPACK_ROW_LENGTH, GL_UNPACK_ALIGNMENT) and glGetPolygonStipple under the pack state; a display-listed stipple keeps the pattern unpacked at compile time; buffer height not a multiple of 32 */
#include "case.h"
static void dump(const char *what, const GLubyte *b, int n) {
    printf("%s:", what);
    for (int i = 0; i < n; i++) printf(" %02x", b[i]);
    printf("\n");
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 40, 45);
    case_window_ortho();
    glClear(GL_COLOR_BUFFER_BIT);
    GLubyte src[8 * 40];
    for (int i = 0; i < (int)sizeof src; i++) src[i] = (GLubyte)(i * 29 + 7);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 48);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 5);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glPolygonStipple(src);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    GLubyte out[128];
    glGetPolygonStipple(out);
    dump("default pack", out, 16);
    GLubyte out2[8 * 34];
    memset(out2, 0xAB, sizeof out2);
    glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 3);
    glPixelStorei(GL_PACK_ROW_LENGTH, 40);
    glPixelStorei(GL_PACK_SKIP_ROWS, 1);
    glGetPolygonStipple(out2);
    dump("lsb pack", out2, 24);
    glPixelStorei(GL_PACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glEnable(GL_POLYGON_STIPPLE);
    glColor3f(1, 0.5f, 0);
    glRectf(0, 0, 20, 45);
    /* A list compiled now keeps this pattern. */
    GLubyte other[128];
    for (int i = 0; i < 128; i++) other[i] = (GLubyte)(i & 1 ? 0xF0 : 0x3C);
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glPolygonStipple(other);
    glEndList();
    for (int i = 0; i < 128; i++) other[i] = 0;
    glCallList(l);
    glColor3f(0, 0.5f, 1);
    glRectf(20, 0, 40, 45);
    glGetPolygonStipple(out);
    dump("after list", out, 8);
    return case_finish();
}
