/* clause: GL 2.1 §5.2 the name stack: glInitNames, glPushName, glPopName, glLoadName (hits recorded before each change), GL_NAME_STACK_DEPTH and GL_MAX_NAME_STACK_DEPTH (64), overflow and underflow errors, glLoadName on an empty stack INVALID_OPERATION, name commands outside GL_SELECT ignored, inside Begin/End errors, in display lists; docs/mesa-findings.md "Pixel path" §11 */
#include "pixel.h"
static void tri(void) { glBegin(GL_TRIANGLES); glVertex2f(2, 2); glVertex2f(10, 2); glVertex2f(6, 8); glEnd(); }
static void depth(const char *w) { GLint d; glGetIntegerv(GL_NAME_STACK_DEPTH, &d); printf("%s: NAME_STACK_DEPTH %d\n", w, d); }
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    px_ortho();
    GLint m; glGetIntegerv(GL_MAX_NAME_STACK_DEPTH, &m); printf("MAX_NAME_STACK_DEPTH %d\n", m);
    glPushName(5); glLoadName(6); glPopName(); px_err("name commands in RENDER mode"); depth("  after");
    px_select();
    tri(); glPushName(1); tri(); glPushName(2); tri(); glLoadName(3); glLoadName(4); tri(); glPopName(); glPushName(0xffffffffu); tri();
    depth("  inside"); glInitNames(); depth("  after InitNames"); tri();
    px_sel_dump("sequence", glRenderMode(GL_RENDER));
    px_select();
    glLoadName(9); px_err("LoadName on an empty stack");
    glPopName(); px_err("PopName on an empty stack");
    for (int i = 0; i < 64; i++) glPushName(i);
    px_err("64 pushes"); depth("  after");
    tri(); glPushName(64); px_err("65th push"); depth("  after");
    tri(); glPopName(); tri();
    glBegin(GL_POINTS); glPushName(1); glEnd(); px_err("PushName inside Begin/End");
    GLint hits = glRenderMode(GL_RENDER);
    printf("deep stack: %d hits;", hits);
    int i = 0; for (int h = 0; h < hits; h++) { GLuint n = px_sb[i]; printf(" [%u names, last %u]", n, n ? px_sb[i + 2 + n] : 0); i += 3 + n; }
    printf("\n");
    depth("back in RENDER");
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE); glPushName(40); tri(); glLoadName(41); tri(); glPopName(); glEndList();
    px_select(); glPushName(39); glCallList(l); glCallList(l); px_sel_dump("from a display list", glRenderMode(GL_RENDER));
    return case_finish();
}
