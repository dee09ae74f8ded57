/* clause: GL 2.1 §2.8 glDrawArrays/glDrawElements/glDrawRangeElements validation as Mesa main/draw.c: glDrawArrays checks the count, then the mode, even for count 0, and not `first` (a negative first with count 0 is no error; with a positive count Mesa reads before the arrays, not tested); glDrawElements checks the count before the mode and type */
#include "case.h"
static GLfloat verts[] = {2.5f, 2.5f, 12.5f, 2.5f, 22.5f, 2.5f};
static GLubyte idx[] = {0, 1, 2};
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    glEnableClientState(GL_VERTEX_ARRAY); glVertexPointer(2, GL_FLOAT, 0, verts);
    glDrawArrays(0x1234, 0, 0); case_errors("DrawArrays bad mode count 0");
    glDrawArrays(0x1234, -1, 0); case_errors("DrawArrays bad mode first -1 count 0");
    glDrawArrays(GL_POINTS, -1, 0); case_errors("DrawArrays first -1 count 0");
    glDrawArrays(0x1234, 0, -1); case_errors("DrawArrays bad mode count -1");
    glDrawElements(0x1234, 0, GL_UNSIGNED_BYTE, idx); case_errors("DrawElements bad mode count 0");
    glDrawElements(GL_POINTS, 0, GL_FLOAT, idx); case_errors("DrawElements bad type count 0");
    glDrawElements(0x1234, -1, GL_FLOAT, idx); case_errors("DrawElements all bad");
    glDrawRangeElements(0x1234, 0, 2, 0, GL_UNSIGNED_BYTE, idx); case_errors("DrawRangeElements bad mode count 0");
    return case_finish();
}
