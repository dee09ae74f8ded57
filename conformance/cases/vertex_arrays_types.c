/* clause: GL 2.1 §2.8 vertex arrays: glVertexPointer/glColorPointer with GL_SHORT, GL_INT, GL_DOUBLE, GL_UNSIGNED_BYTE colours, strides; glDrawElements with UNSIGNED_BYTE/SHORT/INT indices; glArrayElement */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    static const GLshort vs[6] = {2, 2, 30, 4, 10, 30};
    static const GLubyte cu[12] = {255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 0};
    glVertexPointer(2, GL_SHORT, 0, vs);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, cu);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    /* interleaved by hand: x,y,z double + r,g,b float padded, stride 40 */
    struct { GLdouble p[3]; GLfloat c[3]; GLfloat pad; } iv[3] = {
        {{34.3, 2.2, 0}, {1, 1, 0}, 0}, {{62.1, 3.3, 0}, {0, 1, 1}, 0}, {{44.6, 29.7, 0}, {1, 0, 1}, 0}};
    glVertexPointer(3, GL_DOUBLE, sizeof iv[0], iv[0].p);
    glColorPointer(3, GL_FLOAT, sizeof iv[0], iv[0].c);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    static const GLint vi[8] = {4, 36, 28, 34, 30, 60, 6, 58};
    static const GLfloat cf[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1};
    glVertexPointer(2, GL_INT, 0, vi);
    glColorPointer(3, GL_FLOAT, 0, cf);
    static const GLubyte ib[3] = {0, 1, 2};
    static const GLushort is[3] = {0, 2, 3};
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, ib);
    glTranslatef(30, 0, 0);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, is);
    glTranslatef(0, 0, 0);
    static const GLuint ii[3] = {3, 1, 0};
    glTranslatef(2, 0, 0);
    glDrawElements(GL_LINE_LOOP, 3, GL_UNSIGNED_INT, ii);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    glArrayElement(3); glArrayElement(0); glArrayElement(2);
    glEnd();
    case_errors("arrays");
    return case_finish();
}
