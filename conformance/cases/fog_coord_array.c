/* clause: GL 1.4 §2.8 fog-coordinate arrays (glFogCoordPointer, GL_FOG_COORD_ARRAY) feeding GL_FOG_COORD_SRC = GL_FOG_COORD through glDrawArrays, glDrawElements and glArrayElement, and from a buffer object; the pointer's errors and queries */
#define GL_GLEXT_PROTOTYPES
#include "case.h"
#include <GL/glext.h>
static void err(const char *w) { printf("%-32s 0x%04x\n", w, glGetError()); }
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR); glFogf(GL_FOG_START, 0.0f); glFogf(GL_FOG_END, 10.0f);
    GLfloat fc[4] = {0.2f, 0.4f, 1.0f, 1.0f}; glFogfv(GL_FOG_COLOR, fc);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    static const GLfloat pos[] = {-0.9f, -0.9f, -0.1f, -0.9f, -0.1f, -0.1f, -0.9f, -0.1f};
    static const GLfloat fog[] = {0.0f, 10.0f, 5.0f, 2.5f};
    static const GLdouble fogd[] = {8.0, 1.0, 0.0, 4.0};
    glColor3f(1.0f, 0.9f, 0.3f);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glFogCoordPointer(GL_INT, 0, fog); err("type GL_INT");
    glFogCoordPointer(GL_FLOAT, -4, fog); err("stride -4");
    glFogCoordPointer(GL_FLOAT, 0, fog); err("float");
    glEnableClientState(GL_FOG_COORD_ARRAY); err("enable array");
    printf("enabled %d\n", glIsEnabled(GL_FOG_COORD_ARRAY));
    GLint v = -1; glGetIntegerv(GL_FOG_COORD_ARRAY_TYPE, &v); printf("type 0x%x\n", v);
    glDrawArrays(GL_QUADS, 0, 4);
    glPushMatrix(); glTranslatef(1.0f, 0.0f, 0.0f);
    glFogCoordPointer(GL_DOUBLE, 0, fogd);
    GLubyte idx[] = {0, 1, 2, 3};
    glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, idx);
    glPopMatrix();
    glPushMatrix(); glTranslatef(0.0f, 1.0f, 0.0f);
    glBegin(GL_QUADS); for (int i = 0; i < 4; i++) glArrayElement(i); glEnd();
    GLfloat cur = -1; glGetFloatv(GL_CURRENT_FOG_COORD, &cur); printf("current fog coord %g\n", cur);
    glPopMatrix();
    GLuint b; glGenBuffers(1, &b); glBindBuffer(GL_ARRAY_BUFFER, b);
    glBufferData(GL_ARRAY_BUFFER, sizeof fog, fog, GL_STATIC_DRAW);
    glFogCoordPointer(GL_FLOAT, 0, (void *)4); /* from the second value on */
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glPushMatrix(); glTranslatef(1.0f, 1.0f, 0.0f);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glPopMatrix();
    glGetIntegerv(GL_FOG_COORD_ARRAY_BUFFER_BINDING, &v); printf("buffer binding %d\n", v);
    return case_finish();
}
