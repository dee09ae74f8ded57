/* clause: GL 2.1 §2.6.3, §2.8: vertex-array commands between glBegin and glEnd; Mesa's BeginEnd dispatch (every command but the vertex commands a no-op recording GL_INVALID_OPERATION), glArrayElement allowed; docs/mesa-findings.md "Between glBegin and glEnd" */
#include "case.h"
static GLfloat verts[] = {2.5f, 2.5f, 0, 12.5f, 2.5f, 0, 22.5f, 2.5f, 0};
static GLubyte idx[] = {0, 1, 2};
#define T(name, ...) do { glBegin(GL_POINTS); __VA_ARGS__; glEnd(); case_errors(name); } while (0)
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 32, 0, 32, -1, 1); glMatrixMode(GL_MODELVIEW);
    glPointSize(3);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, verts);
    T("glVertexPointer", glVertexPointer(2, GL_FLOAT, 0, verts));
    GLint v; glGetIntegerv(GL_VERTEX_ARRAY_SIZE, &v); printf("vertex array size %d\n", v);
    T("glNormalPointer", glNormalPointer(GL_FLOAT, 0, verts));
    T("glColorPointer", glColorPointer(4, GL_FLOAT, 0, verts));
    T("glSecondaryColorPointer", glSecondaryColorPointer(3, GL_FLOAT, 0, verts));
    T("glTexCoordPointer", glTexCoordPointer(2, GL_FLOAT, 0, verts));
    T("glInterleavedArrays", glInterleavedArrays(GL_V2F, 0, verts));
    glGetIntegerv(GL_VERTEX_ARRAY_SIZE, &v); printf("vertex array size %d\n", v);
    T("glEnableClientState", glEnableClientState(GL_COLOR_ARRAY));
    printf("colour array enabled %d\n", glIsEnabled(GL_COLOR_ARRAY));
    T("glDisableClientState", glDisableClientState(GL_VERTEX_ARRAY));
    printf("vertex array enabled %d\n", glIsEnabled(GL_VERTEX_ARRAY));
    void *p = (void *)verts;
    T("glGetPointerv", glGetPointerv(GL_COLOR_ARRAY_POINTER, &p));
    printf("glGetPointerv wrote its output: %d\n", p != (void *)verts);
    GLint first = 0; GLsizei count = 3; const GLvoid *ip = idx;
    T("glDrawArrays", glDrawArrays(GL_POINTS, 0, 3));
    T("glDrawElements", glDrawElements(GL_POINTS, 3, GL_UNSIGNED_BYTE, idx));
    T("glDrawRangeElements", glDrawRangeElements(GL_POINTS, 0, 2, 3, GL_UNSIGNED_BYTE, idx));
    T("glMultiDrawArrays", glMultiDrawArrays(GL_POINTS, &first, &count, 1));
    T("glMultiDrawElements", glMultiDrawElements(GL_POINTS, &count, GL_UNSIGNED_BYTE, &ip, 1));
    T("glPushClientAttrib", glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT));
    glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &v); printf("client attribute stack depth %d\n", v);
    T("glPopClientAttrib", glPopClientAttrib());
    glColor3f(0, 1, 0);
    T("glArrayElement", glArrayElement(1));
    glColor3f(1, 0, 0);
    glBegin(GL_POINTS); glArrayElement(0); glVertex2f(2.5f, 20.5f); glArrayElement(2); glEnd();
    case_errors("glArrayElement between glVertex calls");
    return case_finish();
}
