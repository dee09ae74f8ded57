/* clause: GL 1.5 §2.9.1 vertex arrays in buffer objects: gl*Pointer offsets into the GL_ARRAY_BUFFER bound at the call, glDrawArrays/glDrawElements/glArrayElement reading buffers, indices from GL_ELEMENT_ARRAY_BUFFER, glBufferSubData and glMapBuffer writes seen by the next draw, display lists dereferencing buffers at compile time, client arrays beside buffer arrays; docs/mesa-findings.md "Buffer objects" */
#define GL_GLEXT_PROTOTYPES
#include "case.h"
#include <GL/glext.h>
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    /* interleaved position (2 floats) + colour (4 ubytes) in one buffer */
    struct { float x, y; GLubyte c[4]; } vtx[4] = {
        {-0.9f, 0.1f, {255, 0, 0, 255}}, {-0.1f, 0.1f, {0, 255, 0, 255}},
        {-0.1f, 0.9f, {0, 0, 255, 255}}, {-0.9f, 0.9f, {255, 255, 0, 255}}};
    GLuint b[4];
    glGenBuffers(4, b);
    glBindBuffer(GL_ARRAY_BUFFER, b[0]);
    glBufferData(GL_ARRAY_BUFFER, sizeof vtx, vtx, GL_STATIC_DRAW);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, sizeof vtx[0], (void *)0);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof vtx[0], (void *)8);
    glBindBuffer(GL_ARRAY_BUFFER, 0); /* the pointers keep b[0] */
    glDrawArrays(GL_QUADS, 0, 4);
    /* indices from an element buffer, drawn shifted right */
    GLushort idx[] = {0, 1, 2, 0, 2, 3};
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof idx, idx, GL_STATIC_DRAW);
    glPushMatrix();
    glTranslatef(1.0f, 0.0f, 0.0f);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, (void *)6); /* the second triangle */
    glPopMatrix();
    /* a buffer update between draws; a mapped write */
    GLubyte grey[4] = {128, 128, 128, 255};
    glBindBuffer(GL_ARRAY_BUFFER, b[0]);
    glBufferSubData(GL_ARRAY_BUFFER, 8, 4, grey);
    GLubyte *m = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    m[12 + 8] = 10; m[12 + 9] = 200; m[12 + 10] = 200;
    glUnmapBuffer(GL_ARRAY_BUFFER);
    glPushMatrix();
    glTranslatef(0.0f, -1.0f, 0.0f);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, (void *)0);
    glPopMatrix();
    /* a list compiled from the buffer, then the buffer changed: the list keeps the old data */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glPushMatrix(); glTranslatef(1.0f, -1.0f, 0.0f);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    glPopMatrix();
    glEndList();
    GLubyte white[4] = {255, 255, 255, 255};
    glBufferSubData(GL_ARRAY_BUFFER, 8, 4, white);
    glCallList(list);
    /* glArrayElement from the buffer, a client colour array beside it */
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    static const GLfloat cc[] = {1, 0, 1, 1, 0, 1, 1, 1, 1, 1, 1, 1, 0.5f, 0.5f, 0.5f, 1};
    glColorPointer(4, GL_FLOAT, 0, cc);
    glPushMatrix(); glTranslatef(0.45f, -0.45f, 0.0f); glScalef(0.5f, 0.5f, 1.0f);
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; i++) glArrayElement(i);
    glEnd();
    glPopMatrix();
    /* glMultiDrawElements from the element buffer: entries are offsets, 0 among them */
    glEnableClientState(GL_COLOR_ARRAY);
    glBindBuffer(GL_ARRAY_BUFFER, b[0]);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof vtx[0], (void *)8);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    GLsizei counts[2] = {3, 3};
    const void *offsets[2] = {(void *)0, (void *)6};
    glPushMatrix(); glTranslatef(0.55f, 0.55f, 0.0f); glScalef(0.4f, 0.4f, 1.0f);
    glMultiDrawElements(GL_TRIANGLES, counts, GL_UNSIGNED_SHORT, offsets, 2);
    glPopMatrix();
    printf("multidraw error 0x%x\n", glGetError());
    GLint bound = -1; glGetIntegerv(GL_COLOR_ARRAY_BUFFER_BINDING, &bound);
    printf("colour array buffer %d\n", bound);
    glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &bound);
    printf("vertex array buffer %d\n", bound);
    return case_finish();
}
