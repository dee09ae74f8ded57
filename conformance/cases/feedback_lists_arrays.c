/* clause: GL 2.1 §5.3, §2.8, §5.4 feedback of vertex arrays (glDrawArrays, glDrawElements, glArrayElement), display lists and their nesting, glRect, with colours and culling as in immediate mode; docs/mesa-findings.md "Pixel path" §10 */
#include "pixel.h"
static const GLfloat v[] = {2, 2, 20, 3, 12, 18, 30, 4, 44, 8, 36, 20, 50, 30, 60, 40, 55, 46};
static const GLfloat c[] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 0, 0, 1, 1, 1, 0, 1, 0.5f, 0.5f, 0.5f, 0.2f, 0.4f, 0.6f, 0.9f, 0.8f, 0.7f};
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 48);
    px_ortho();
    glEnableClientState(GL_VERTEX_ARRAY); glVertexPointer(2, GL_FLOAT, 0, v);
    glEnableClientState(GL_COLOR_ARRAY); glColorPointer(3, GL_FLOAT, 0, c);
    px_feedback(GL_3D_COLOR);
    glDrawArrays(GL_TRIANGLES, 0, 9);
    glDrawArrays(GL_LINE_STRIP, 2, 4);
    GLushort idx[] = {8, 0, 4, 1, 7};
    glDrawElements(GL_TRIANGLE_FAN, 5, GL_UNSIGNED_SHORT, idx);
    glBegin(GL_POINTS); glArrayElement(3); glArrayElement(6); glEnd();
    px_fb_dump("arrays", glRenderMode(GL_RENDER));
    glDisableClientState(GL_COLOR_ARRAY);
    GLuint l = glGenLists(2);
    glNewList(l, GL_COMPILE); glColor3f(0.5f, 0.25f, 1); glBegin(GL_QUADS); glVertex2f(1, 1); glVertex2f(9, 1); glVertex2f(9, 9); glVertex2f(1, 9); glEnd(); glRectf(20, 20, 30, 25); glEndList();
    glNewList(l + 1, GL_COMPILE); glDrawArrays(GL_POINTS, 0, 3); glCallList(l); glPassThrough(5); glEndList();
    glEnable(GL_CULL_FACE);
    px_feedback(GL_3D_COLOR);
    glCallList(l + 1);
    glTranslatef(5, 5, 0); glCallList(l);
    px_fb_dump("lists (culling back faces)", glRenderMode(GL_RENDER));
    glDisable(GL_CULL_FACE);
    px_select();
    glLoadName(7); glDrawArrays(GL_TRIANGLES, 0, 3); glLoadName(8); glCallList(l); glLoadName(9); glDrawArrays(GL_POINTS, 6, 3);
    px_sel_dump("selection of the same", glRenderMode(GL_RENDER));
    return case_finish();
}
