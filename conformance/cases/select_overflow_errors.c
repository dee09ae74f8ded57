/* clause: GL 2.1 §5.2 selection buffer overflow (glRenderMode returns -1, the records that fitted are written, a partial record is cut), glSelectBuffer errors (negative size, while in GL_SELECT), GL_SELECT without a buffer INVALID_OPERATION, GL_SELECTION_BUFFER_SIZE and pointer queries, the hit count on switching modes; docs/mesa-findings.md "Pixel path" §11 */
#include "pixel.h"
static void tri(void) { glBegin(GL_TRIANGLES); glVertex2f(2, 2); glVertex2f(10, 2); glVertex2f(6, 8); glEnd(); }
static void q(const char *w) { GLint s, m; GLvoid *p; glGetIntegerv(GL_SELECTION_BUFFER_SIZE, &s); glGetIntegerv(GL_RENDER_MODE, &m); glGetPointerv(GL_SELECTION_BUFFER_POINTER, &p);
    printf("%s: SELECTION_BUFFER_SIZE %d RENDER_MODE 0x%04x POINTER %s\n", w, s, m, p == (GLvoid *)px_sb ? "buffer" : p ? "other" : "NULL"); }
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    px_ortho();
    q("initial");
    glRenderMode(GL_SELECT); px_err("SELECT without a buffer"); q("  after"); glRenderMode(GL_RENDER); px_err("  back");
    glSelectBuffer(-1, px_sb); px_err("SelectBuffer -1");
    for (int size = 0; size <= 9; size++) {
        for (int i = 0; i < 16; i++) px_sb[i] = 0xdeadbeef;
        glSelectBuffer(size, px_sb); glRenderMode(GL_SELECT); glInitNames();
        glPushName(1); tri(); glLoadName(2); tri(); glPushName(3); tri();
        GLint h = glRenderMode(GL_RENDER);
        printf("size %d: %d;", size, h); for (int i = 0; i < 12; i++) printf(" %x", px_sb[i]); printf("\n");
    }
    glSelectBuffer(16, px_sb); glRenderMode(GL_SELECT);
    glSelectBuffer(8, px_sb); px_err("SelectBuffer while in SELECT"); q("  after");
    glPushName(1); tri();
    printf("SELECT -> FEEDBACK without a feedback buffer: %d", glRenderMode(GL_FEEDBACK)); px_err(""); q("  after");
    glRenderMode(GL_RENDER);
    glSelectBuffer(16, px_sb); glRenderMode(GL_SELECT); glInitNames();
    printf("SELECT -> SELECT with no hits: %d\n", glRenderMode(GL_SELECT));
    glPushName(8); tri(); glInitNames(); tri();
    printf("hits with InitNames: %d\n", glRenderMode(GL_RENDER));
    glBegin(GL_POINTS); glSelectBuffer(4, px_sb); glEnd(); px_err("SelectBuffer inside Begin/End");
    glBegin(GL_POINTS); glInitNames(); glEnd(); px_err("InitNames inside Begin/End");
    return case_finish();
}
