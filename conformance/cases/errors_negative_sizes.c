/* clause: GL 2.1 §2.5 GL_INVALID_VALUE for negative sizes and counts (glViewport, glScissor, glLineWidth, glPointSize, glDrawArrays, glDrawElements, glReadPixels, glVertexPointer); mesa-behaviour.md §2 errors */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLubyte px[4];
    glViewport(0, 0, -1, 4); case_errors("glViewport width -1");
    glScissor(0, 0, 4, -1); case_errors("glScissor height -1");
    glLineWidth(0); case_errors("glLineWidth(0)");
    glLineWidth(-1); case_errors("glLineWidth(-1)");
    glPointSize(0); case_errors("glPointSize(0)");
    glPointSize(-2); case_errors("glPointSize(-2)");
    glDrawArrays(GL_TRIANGLES, 0, -1); case_errors("glDrawArrays count -1");
    glDrawElements(GL_TRIANGLES, -1, GL_UNSIGNED_BYTE, px); case_errors("glDrawElements count -1");
    glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); case_errors("glReadPixels width -1");
    glVertexPointer(5, GL_FLOAT, 0, px); case_errors("glVertexPointer size 5");
    glVertexPointer(3, GL_FLOAT, -4, px); case_errors("glVertexPointer stride -4");
    glColorPointer(2, GL_FLOAT, 0, px); case_errors("glColorPointer size 2");
    glGenLists(-1); case_errors("glGenLists(-1)");
    glDeleteLists(1, -1); case_errors("glDeleteLists range -1");
    GLfloat lw, ps;
    glGetFloatv(GL_LINE_WIDTH, &lw);
    glGetFloatv(GL_POINT_SIZE, &ps);
    printf("line width %g point size %g (unchanged)\n", lw, ps);
    return case_finish();
}
