/* clause: GL 2.1 §5.4 glMultiDrawArrays compiled into a display list (GL_COMPILE and GL_COMPILE_AND_EXECUTE): vbo_save_api.c save_MultiDrawArrays checks the mode, drawcount < 0, then any count[i] < 0 as compile errors (_mesa_compile_error: stored in the list and raised by every glCallList, raised at once too unless GL_COMPILE) and compiles nothing; valid multi-draws of arrays and elements compile as their single draws */
#include "case.h"
static GLfloat verts[] = {2.5f, 2.5f, 12.5f, 2.5f, 22.5f, 2.5f, 2.5f, 12.5f, 12.5f, 12.5f, 22.5f, 12.5f, 2.5f, 22.5f, 12.5f, 22.5f};
static GLubyte i0[] = {0, 1, 2}, i1[] = {3, 4, 5}, i2[] = {6, 7};
static int lit(void) { static GLubyte px[32*32*4]; glReadPixels(0,0,32,32,GL_RGBA,GL_UNSIGNED_BYTE,px); int n=0; for (int i=0;i<32*32;i++) n+=px[4*i]!=0; glClear(GL_COLOR_BUFFER_BIT); return n; }
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 32, 0, 32, -1, 1); glMatrixMode(GL_MODELVIEW);
    glPointSize(3); glEnableClientState(GL_VERTEX_ARRAY); glVertexPointer(2, GL_FLOAT, 0, verts);
    GLint first[3] = {0, 3, 6}; GLsizei count[3] = {3, 3, 2}, neg[3] = {3, -1, 2};
    const GLvoid *ind[3] = {i0, i1, i2}, *ind_null[3] = {i0, NULL, i2};
    for (int m = 0; m < 2; m++) {
      GLenum mode = m ? GL_COMPILE_AND_EXECUTE : GL_COMPILE;
      printf("mode %s\n", m ? "compile and execute" : "compile");
      glNewList(1, mode); glMultiDrawArrays(GL_POINTS, first, neg, 3); glEndList(); case_errors("compile neg arrays"); printf(" lit %d\n", lit());
      glCallList(1); case_errors("call"); printf(" lit %d\n", lit());
      glNewList(1, mode); glMultiDrawArrays(0x1234, first, count, 3); glEndList(); case_errors("compile badmode arrays"); printf(" lit %d\n", lit());
      glCallList(1); case_errors("call"); printf(" lit %d\n", lit());
      glNewList(1, mode); glMultiDrawArrays(0x1234, first, count, 0); glEndList(); case_errors("compile badmode 0 arrays"); printf(" lit %d\n", lit());
      glCallList(1); case_errors("call"); printf(" lit %d\n", lit());
      glNewList(1, mode); glMultiDrawArrays(GL_POINTS, first, count, 3); glMultiDrawElements(GL_LINE_LOOP, count, GL_UNSIGNED_BYTE, ind, 3); glEndList(); case_errors("compile good"); printf(" lit %d\n", lit());
      glCallList(1); case_errors("call"); printf(" lit %d\n", lit());
    }
    return case_finish();
}
