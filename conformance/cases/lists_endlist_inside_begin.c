/* clause: GL 2.1 §5.4 glEndList, §2.6.3; Mesa dlist.c _mesa_EndList ends a GL_COMPILE_AND_EXECUTE list even between glBegin and glEnd, the executed primitive stays open; a GL_COMPILE list may end inside its block; docs/mesa-findings.md "Display lists" */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 32, 0, 32, -1, 1); glMatrixMode(GL_MODELVIEW);
    glColor3f(1, 1, 1);
    glNewList(1, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_TRIANGLES);
    glVertex2f(2, 2); glVertex2f(12, 2); glVertex2f(2, 12);
    glVertex2f(18, 2);
    glEndList();
    glVertex2f(28, 2); glVertex2f(18, 12);
    glEnd();
    case_errors("glEndList inside a compile-and-execute block, then the block completed");
    GLint li; glGetIntegerv(GL_LIST_INDEX, &li); printf("list index after %d, glIsList(1) %d\n", li, glIsList(1));
    /* list 1 now holds glBegin and four vertices without glEnd: replayed, the block stays open */
    glTranslatef(0, 14, 0);
    glCallList(1);
    glVertex2f(28, 2); glVertex2f(18, 12);
    glEnd();
    case_errors("glCallList(1) then the block completed");
    /* a GL_COMPILE list ending inside its block (not replayed: Mesa's loopback replays such a
     * block with wrong positions, docs/probes/misc/p_open_block_replay.c) */
    glLoadIdentity();
    glNewList(2, GL_COMPILE); glBegin(GL_TRIANGLES); glVertex2f(2, 16); glVertex2f(8, 16); glEndList();
    case_errors("glEndList inside a compiled block");
    glGetIntegerv(GL_LIST_INDEX, &li); printf("list index after %d, glIsList(2) %d\n", li, glIsList(2));
    glBegin(GL_POINTS); glVertex2f(30.5f, 30.5f); glEnd();
    case_errors("a point after");
    return case_finish();
}
