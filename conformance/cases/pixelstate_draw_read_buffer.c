/* clause: GL 2.1 §4.2.1, §4.3.3 glDrawBuffer/glReadBuffer on a single-buffered OSMesa context as Mesa answers them: FRONT, FRONT_LEFT, LEFT, FRONT_AND_BACK, BACK and BACK_LEFT accepted (the buffer has one colour buffer: all draw to it), RIGHT, AUXi and COLOR_ATTACHMENT0 INVALID_OPERATION, NONE draws nothing (clears, primitives, bitmaps, DrawPixels), glReadBuffer(NONE) makes reads INVALID_OPERATION, queries, push/pop; docs/mesa-findings.md "Pixel path" §6 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 16);
    px_ortho(); px_clear();
    GLenum bufs[] = {GL_FRONT, GL_FRONT_LEFT, GL_LEFT, GL_FRONT_AND_BACK, GL_BACK, GL_BACK_LEFT, GL_FRONT_RIGHT, GL_RIGHT, GL_AUX0, GL_AUX3, GL_NONE, 0x1234, GL_COLOR_ATTACHMENT0_EXT};
    const char *names[] = {"FRONT", "FRONT_LEFT", "LEFT", "FRONT_AND_BACK", "BACK", "BACK_LEFT", "FRONT_RIGHT", "RIGHT", "AUX0", "AUX3", "NONE", "0x1234", "COLOR_ATTACHMENT0"};
    for (int i = 0; i < 13; i++) {
        GLint d, r;
        glDrawBuffer(GL_FRONT); glReadBuffer(GL_FRONT);
        glDrawBuffer(bufs[i]); GLenum e1 = glGetError(); glGetIntegerv(GL_DRAW_BUFFER, &d);
        glReadBuffer(bufs[i]); GLenum e2 = glGetError(); glGetIntegerv(GL_READ_BUFFER, &r);
        printf("%-18s DrawBuffer %-17s -> 0x%04x  ReadBuffer %-17s -> 0x%04x\n", names[i], px_err_name(e1), d, px_err_name(e2), r);
    }
    glDrawBuffer(GL_FRONT); glReadBuffer(GL_FRONT);
    glClearColor(0, 0, 1, 1); glClear(GL_COLOR_BUFFER_BIT);
    glDrawBuffer(GL_NONE);
    glClearColor(1, 0, 0, 1); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(1, 1, 0); glRecti(1, 1, 5, 5);
    glWindowPos2i(6, 1); glBitmap(8, 1, 0, 0, 0, 0, (const GLubyte *)"\xff");
    GLubyte img[16]; memset(img, 200, 16); glWindowPos2i(10, 1); glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glFinish();
    px_print_rgba("after drawing to NONE", 2, 2); px_print_rgba("bitmap to NONE", 7, 1); px_print_rgba("DrawPixels to NONE", 10, 1);
    glEnable(GL_DEPTH_TEST); glDepthFunc(GL_ALWAYS); glRecti(20, 1, 24, 5); glDisable(GL_DEPTH_TEST);
    printf("depth still written with DrawBuffer NONE: %06x\n", px_depth(21, 2));
    glDrawBuffer(GL_FRONT_AND_BACK); glColor3f(0, 1, 0); glRecti(1, 8, 5, 12); px_print_rgba("FRONT_AND_BACK draws", 2, 9);
    glReadBuffer(GL_NONE);
    GLubyte p[4] = {9, 9, 9, 9}; glReadPixels(2, 9, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p); px_err("ReadPixels with READ_BUFFER NONE");
    printf("  untouched: %u %u %u %u\n", p[0], p[1], p[2], p[3]);
    GLuint z; glReadPixels(21, 2, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z); px_err("depth read with READ_BUFFER NONE");
    glCopyPixels(0, 0, 4, 4, GL_COLOR); px_err("CopyPixels COLOR with READ_BUFFER NONE");
    glReadBuffer(GL_FRONT);
    glPushAttrib(GL_COLOR_BUFFER_BIT); glDrawBuffer(GL_NONE); glPopAttrib();
    GLint d; glGetIntegerv(GL_DRAW_BUFFER, &d); printf("DRAW_BUFFER after PushAttrib(COLOR_BUFFER_BIT), NONE, Pop: 0x%04x\n", d);
    glPushAttrib(GL_PIXEL_MODE_BIT); glReadBuffer(GL_NONE); glPopAttrib();
    glGetIntegerv(GL_READ_BUFFER, &d); printf("READ_BUFFER after PushAttrib(PIXEL_MODE_BIT), NONE, Pop: 0x%04x\n", d);
    GLuint l = glGenLists(1); glNewList(l, GL_COMPILE); glDrawBuffer(GL_NONE); glReadBuffer(GL_NONE); glEndList();
    glGetIntegerv(GL_DRAW_BUFFER, &d); printf("DRAW_BUFFER after compiling: 0x%04x\n", d);
    glCallList(l); glGetIntegerv(GL_DRAW_BUFFER, &d); GLint r; glGetIntegerv(GL_READ_BUFFER, &r);
    printf("after calling: 0x%04x 0x%04x\n", d, r);
    glDrawBuffer(GL_FRONT); glReadBuffer(GL_FRONT);
    glBegin(GL_POINTS); glDrawBuffer(GL_FRONT); glEnd(); px_err("DrawBuffer inside Begin/End");
    return case_finish();
}
