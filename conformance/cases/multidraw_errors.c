/* clause: GL 2.1 §2.8 glMultiDrawArrays, glMultiDrawElements (GL 1.4) and glDrawRangeElements (GL 1.2): Mesa main/draw.c validates the whole call first (drawcount < 0, then the mode, the index type, then any count[i] < 0) and on an error draws nothing; a NULL entry in the client index pointers draws nothing and raises nothing; an invalid mode is an error even with drawcount 0; the counted pixels show what was drawn */
#include "case.h"
static GLfloat verts[] = {2.5f, 2.5f, 12.5f, 2.5f, 22.5f, 2.5f, 2.5f, 12.5f, 12.5f, 12.5f, 22.5f, 12.5f, 2.5f, 22.5f, 12.5f, 22.5f};
static GLubyte i0[] = {0, 1, 2}, i1[] = {3, 4, 5}, i2[] = {6, 7};
static int lit(void) {
    static GLubyte px[32 * 32 * 4];
    glReadPixels(0, 0, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, px);
    int n = 0;
    for (int i = 0; i < 32 * 32; i++) n += px[4 * i] != 0;
    glClear(GL_COLOR_BUFFER_BIT);
    return n;
}
#define T(name, call) do { call; case_errors(name); printf("%s: %d pixels lit\n", name, lit()); } while (0)
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 32, 0, 32, -1, 1); glMatrixMode(GL_MODELVIEW);
    glPointSize(3);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, verts);
    GLint first[3] = {0, 3, 6};
    GLsizei count[3] = {3, 3, 2}, neg[3] = {3, -1, 2};
    const GLvoid *ind[3] = {i0, i1, i2}, *ind_null[3] = {i0, NULL, i2};
    T("glMultiDrawArrays", glMultiDrawArrays(GL_POINTS, first, count, 3));
    T("glMultiDrawArrays drawcount 0", glMultiDrawArrays(GL_POINTS, first, count, 0));
    T("glMultiDrawArrays drawcount -1", glMultiDrawArrays(GL_POINTS, first, count, -1));
    T("glMultiDrawArrays count[1] -1", glMultiDrawArrays(GL_POINTS, first, neg, 3));
    T("glMultiDrawArrays bad mode", glMultiDrawArrays(0x1234, first, count, 3));
    T("glMultiDrawArrays bad mode, count[1] -1", glMultiDrawArrays(0x1234, first, neg, 3));
    T("glMultiDrawArrays bad mode, drawcount 0", glMultiDrawArrays(0x1234, first, count, 0));
    T("glMultiDrawArrays bad mode, drawcount -1", glMultiDrawArrays(0x1234, first, count, -1));
    T("glMultiDrawArrays line strips", glMultiDrawArrays(GL_LINE_STRIP, first, count, 3));
    T("glMultiDrawElements", glMultiDrawElements(GL_POINTS, count, GL_UNSIGNED_BYTE, ind, 3));
    T("glMultiDrawElements drawcount 0", glMultiDrawElements(GL_POINTS, count, GL_UNSIGNED_BYTE, ind, 0));
    T("glMultiDrawElements drawcount -1", glMultiDrawElements(GL_POINTS, count, GL_UNSIGNED_BYTE, ind, -1));
    T("glMultiDrawElements count[1] -1", glMultiDrawElements(GL_POINTS, neg, GL_UNSIGNED_BYTE, ind, 3));
    T("glMultiDrawElements bad mode", glMultiDrawElements(0x1234, count, GL_UNSIGNED_BYTE, ind, 3));
    T("glMultiDrawElements bad type", glMultiDrawElements(GL_POINTS, count, GL_FLOAT, ind, 3));
    T("glMultiDrawElements bad type, count[1] -1", glMultiDrawElements(GL_POINTS, neg, GL_FLOAT, ind, 3));
    T("glMultiDrawElements bad mode and type", glMultiDrawElements(0x1234, count, GL_FLOAT, ind, 3));
    T("glMultiDrawElements bad mode, drawcount 0", glMultiDrawElements(0x1234, count, GL_UNSIGNED_BYTE, ind, 0));
    T("glMultiDrawElements NULL indices[1]", glMultiDrawElements(GL_POINTS, count, GL_UNSIGNED_BYTE, ind_null, 3));
    T("glMultiDrawElements NULL indices[1], count[1] -1", glMultiDrawElements(GL_POINTS, neg, GL_UNSIGNED_BYTE, ind_null, 3));
    T("glMultiDrawElements line loops", glMultiDrawElements(GL_LINE_LOOP, count, GL_UNSIGNED_BYTE, ind, 3));
    T("glDrawRangeElements", glDrawRangeElements(GL_POINTS, 3, 5, 3, GL_UNSIGNED_BYTE, i1));
    T("glDrawRangeElements end < start", glDrawRangeElements(GL_POINTS, 5, 3, 3, GL_UNSIGNED_BYTE, i1));
    T("glDrawRangeElements end < start, count -1", glDrawRangeElements(GL_POINTS, 5, 3, -1, GL_UNSIGNED_BYTE, i1));
    T("glDrawRangeElements count -1", glDrawRangeElements(GL_POINTS, 3, 5, -1, GL_UNSIGNED_BYTE, i1));
    T("glDrawRangeElements bad mode", glDrawRangeElements(0x1234, 3, 5, 3, GL_UNSIGNED_BYTE, i1));
    T("glDrawRangeElements bad type", glDrawRangeElements(GL_POINTS, 3, 5, 3, GL_FLOAT, i1));
    glMultiDrawArrays(GL_POINTS, first, count, 2);
    return case_finish();
}
