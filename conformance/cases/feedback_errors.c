/* clause: GL 2.1 §5.3, §5.2 glRenderMode and glFeedbackBuffer state and errors: overflow (glRenderMode returns -1, the buffer holds what fitted), negative size INVALID_VALUE, bad type INVALID_ENUM, a buffer change in feedback mode INVALID_OPERATION, GL_FEEDBACK without a buffer INVALID_OPERATION, bad modes INVALID_ENUM, the previous mode's count, GL_RENDER_MODE and GL_FEEDBACK_BUFFER_* queries; docs/mesa-findings.md "Pixel path" §10 */
#include "pixel.h"
static void q(const char *w) {
    GLint m, sz, ty; GLvoid *p; glGetIntegerv(GL_RENDER_MODE, &m); glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE, &sz); glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, &ty);
    glGetPointerv(GL_FEEDBACK_BUFFER_POINTER, &p);
    printf("%s: RENDER_MODE 0x%04x FEEDBACK_BUFFER_SIZE %d TYPE 0x%04x POINTER %s\n", w, m, sz, ty, p == (GLvoid *)px_fb ? "buffer" : p == NULL ? "NULL" : "other");
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    px_ortho();
    q("initial");
    glRenderMode(GL_FEEDBACK); px_err("FEEDBACK without a buffer"); q("  after");
    glFeedbackBuffer(-1, GL_2D, px_fb); px_err("FeedbackBuffer -1");
    glFeedbackBuffer(8, 0x1234, px_fb); px_err("FeedbackBuffer bad type");
    glFeedbackBuffer(0, GL_2D, px_fb); px_err("FeedbackBuffer size 0"); q("  after");
    glFeedbackBuffer(7, GL_3D, px_fb); px_err("FeedbackBuffer 7 3D"); q("  after");
    for (int i = 0; i < 16; i++) px_fb[i] = -99;
    printf("enter: %d\n", glRenderMode(GL_FEEDBACK)); q("  in feedback");
    glFeedbackBuffer(8, GL_2D, px_fb); px_err("FeedbackBuffer while in feedback mode");
    glBegin(GL_POINTS); glVertex2f(1, 2); glVertex2f(3, 4); glVertex2f(5, 6); glEnd();
    GLint n = glRenderMode(GL_RENDER); printf("overflowed: %d;", n); for (int i = 0; i < 10; i++) printf(" %g", px_fb[i]); printf("\n");
    glFeedbackBuffer(8, GL_2D, px_fb); glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS); glVertex2f(1, 2); glVertex2f(3, 4); glEnd();
    printf("exact fit: %d\n", glRenderMode(GL_FEEDBACK)); px_err("  FEEDBACK -> FEEDBACK");
    glBegin(GL_POINTS); glVertex2f(1, 2); glEnd();
    printf("again: %d\n", glRenderMode(GL_SELECT)); px_err("  FEEDBACK -> SELECT without a select buffer"); q("  after");
    printf("to RENDER: %d\n", glRenderMode(GL_RENDER)); q("  after");
    printf("RENDER -> RENDER: %d\n", glRenderMode(GL_RENDER));
    glRenderMode(0x1234); px_err("RenderMode bogus"); q("  after");
    glBegin(GL_POINTS); printf("inside Begin/End: %d", glRenderMode(GL_RENDER)); glEnd(); px_err("");
    glPassThrough(1); px_err("PassThrough in RENDER mode");
    glBegin(GL_POINTS); glPassThrough(1); glEnd(); px_err("PassThrough inside Begin/End");
    GLuint l = glGenLists(1); glNewList(l, GL_COMPILE); glPassThrough(7); glRenderMode(GL_FEEDBACK); glEndList(); px_err("compiling PassThrough and RenderMode");
    glFeedbackBuffer(64, GL_2D, px_fb); glRenderMode(GL_FEEDBACK); q("  in feedback"); glCallList(l); px_fb_dump("the list", glRenderMode(GL_RENDER));
    return case_finish();
}
