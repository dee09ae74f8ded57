/* clause: GL 2.1 §4.2.3-4.2.4, table 6.21 the accumulation buffer of OSMesaCreateContextExt(accumBits): 8, 16 and 32 all give 16-bit signed channels, 0 none; GL_ACCUM_*_BITS and GL_ACCUM_CLEAR_VALUE through all four getters, glClearAccum clamped to [-1,1], GL_ACCUM_BUFFER_BIT push/pop, errors without a buffer; docs/mesa-findings.md "Pixel path" §8 */
#include "pixel.h"
static void q(const char *what) {
    GLint b[4]; GLfloat c[4]; GLdouble d[4]; GLboolean bb[4]; GLint ci[4];
    glGetIntegerv(GL_ACCUM_RED_BITS, &b[0]); glGetIntegerv(GL_ACCUM_GREEN_BITS, &b[1]); glGetIntegerv(GL_ACCUM_BLUE_BITS, &b[2]); glGetIntegerv(GL_ACCUM_ALPHA_BITS, &b[3]);
    glGetFloatv(GL_ACCUM_CLEAR_VALUE, c); glGetDoublev(GL_ACCUM_CLEAR_VALUE, d); glGetBooleanv(GL_ACCUM_CLEAR_VALUE, bb); glGetIntegerv(GL_ACCUM_CLEAR_VALUE, ci);
    printf("%s: bits %d %d %d %d clear %.9g %.9g %.9g %.9g / %.17g / %d %d %d %d / %d %d %d %d\n", what, b[0], b[1], b[2], b[3], c[0], c[1], c[2], c[3], d[0], bb[0], bb[1], bb[2], bb[3], ci[0], ci[1], ci[2], ci[3]);
}
int main(int argc, char **argv) {
    int bits[] = {0, 8, 16, 32};
    static unsigned char buf[8 * 8 * 4];
    for (int k = 0; k < 4; k++) {
        OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, bits[k], NULL);
        OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 8, 8);
        if (k == 0) case_info();
        char w[32]; snprintf(w, sizeof w, "accumBits %d", bits[k]); q(w);
        glClearAccum(0.25f, -0.5f, 2, -3); q("  ClearAccum(.25, -.5, 2, -3)");
        glAccum(GL_LOAD, 1); px_err("  Accum(LOAD)");
        glClear(GL_ACCUM_BUFFER_BIT); px_err("  Clear(ACCUM_BUFFER_BIT)");
        OSMesaDestroyContext(c);
    }
    px_begin_accum(argc, argv, 8, 8, 16);
    glClearAccum(0.1f, 0.2f, 0.3f, 0.4f);
    glPushAttrib(GL_ACCUM_BUFFER_BIT); glClearAccum(1, 1, 1, 1); q("pushed, changed"); glPopAttrib(); q("popped");
    glPushAttrib(GL_COLOR_BUFFER_BIT); glClearAccum(0, 0, 0, 0); glPopAttrib(); q("COLOR_BUFFER_BIT does not hold it");
    GLuint l = glGenLists(1); glNewList(l, GL_COMPILE); glClearAccum(0.5f, 0.5f, 0.5f, 0.5f); glEndList(); q("after compiling ClearAccum");
    glCallList(l); q("after calling");
    glAccum(0x1234, 1); px_err("Accum bogus op");
    glBegin(GL_POINTS); glAccum(GL_LOAD, 1); glEnd(); px_err("Accum inside Begin/End");
    glBegin(GL_POINTS); glClearAccum(0, 0, 0, 0); glEnd(); px_err("ClearAccum inside Begin/End");
    glAccum(GL_MULT, 1e30f); px_err("Accum value 1e30 (not checked)");
    return case_finish();
}
