/* clause: GL 2.1 §2.11.2 GL_STACK_OVERFLOW / GL_STACK_UNDERFLOW for each matrix stack, the matrix unchanged; mesa-behaviour.md §2 errors (32nd push overflows) */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    static const GLenum modes[3] = {GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE};
    static const GLenum depths[3] = {GL_MODELVIEW_STACK_DEPTH, GL_PROJECTION_STACK_DEPTH, GL_TEXTURE_STACK_DEPTH};
    for (int m = 0; m < 3; m++) {
        glMatrixMode(modes[m]);
        glPopMatrix();
        case_errors("pop at depth 1");
        int pushes = 0;
        for (int i = 0; i < 40; i++) {
            glPushMatrix();
            GLenum e = glGetError();
            if (e != GL_NO_ERROR) {
                printf("mode 0x%04x: push %d gives 0x%04x\n", modes[m], i + 1, e);
                break;
            }
            pushes++;
        }
        GLint d;
        glGetIntegerv(depths[m], &d);
        printf("mode 0x%04x: %d pushes succeeded, depth %d\n", modes[m], pushes, d);
        glTranslatef(1, 0, 0);
        for (int i = 0; i < pushes; i++) glPopMatrix();
        glGetIntegerv(depths[m], &d);
        printf("after pops depth %d\n", d);
        case_errors("pops");
    }
    return case_finish();
}
