/* clause: GL 2.1 §5.4 display lists: GL_COMPILE vs GL_COMPILE_AND_EXECUTE, nested glCallList, state and matrix calls recorded, glCallLists with offsets (glListBase), glIsList/glDeleteLists */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    GLuint base = glGenLists(3);
    glNewList(base, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(2, 2);
    glColor3f(0, 1, 0); glVertex2f(18, 3);
    glColor3f(0, 0, 1); glVertex2f(8, 17);
    glEnd();
    glEndList();
    glNewList(base + 1, GL_COMPILE_AND_EXECUTE);
    glTranslatef(20, 0, 0);
    glCallList(base);
    glEndList();
    glNewList(base + 2, GL_COMPILE);
    glPushMatrix();
    glTranslatef(0, 22, 0);
    glShadeModel(GL_FLAT);
    glCallList(base + 1);
    glPopMatrix();
    glEndList();
    glLoadIdentity();
    glCallList(base + 2);
    glShadeModel(GL_SMOOTH);
    glLoadIdentity();
    glTranslatef(0, 44, 0);
    glListBase(base);
    static const GLubyte offs[3] = {0, 1, 1};
    glCallLists(3, GL_UNSIGNED_BYTE, offs);
    GLint mode;
    glGetIntegerv(GL_SHADE_MODEL, &mode);
    printf("shade model after lists 0x%04x\n", mode);
    printf("glIsList %d %d %d\n", glIsList(base), glIsList(base + 2), glIsList(base + 7));
    glDeleteLists(base, 1);
    printf("after delete glIsList(base) %d\n", glIsList(base));
    glEndList();
    case_errors("glEndList without glNewList");
    glNewList(0, GL_COMPILE);
    case_errors("glNewList(0)");
    return case_finish();
}
