/* clause: GL 2.1 §2.8 DrawArrays/DrawElements of GL_POLYGON and GL_QUAD_STRIP; mesa-behaviour.md §4.1 */
#include "case.h"
int main(int argc, char **argv) {
    static const GLfloat pos[6][2] = {{3.2f, 4.1f}, {28.6f, 3.3f}, {30.1f, 28.4f}, {16.2f, 30.3f}, {2.6f, 22.2f}, {1.0f, 12.0f}};
    static const GLfloat col[6][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}, {1, 0, 1}, {0, 1, 1}};
    static const GLushort idx[6] = {0, 1, 2, 3, 4, 5};
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glColorPointer(3, GL_FLOAT, 0, col);
    glDrawArrays(GL_POLYGON, 0, 6);
    glTranslatef(32, 0, 0);
    glDrawElements(GL_POLYGON, 6, GL_UNSIGNED_SHORT, idx);
    glTranslatef(-32, 32, 0);
    glDrawArrays(GL_QUAD_STRIP, 0, 4);
    glTranslatef(32, 0, 0);
    glDrawElements(GL_QUAD_STRIP, 4, GL_UNSIGNED_SHORT, idx);
    return case_finish();
}
