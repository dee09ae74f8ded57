/* clause: GL 2.1 §2.8 secondary colour arrays (glSecondaryColorPointer, sizes/types) with GL_COLOR_SUM and lighting off, glDrawArrays and glDrawElements; points and lines take the sum too */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glClear(GL_COLOR_BUFFER_BIT);
    static const GLfloat pos[8] = {2.3f, 2.2f, 61.6f, 3.1f, 60.2f, 40.7f, 3.1f, 38.4f};
    static const GLubyte prim[16] = {200, 20, 40, 255, 10, 150, 30, 255, 50, 40, 180, 255, 90, 90, 90, 255};
    static const GLubyte sec_ub[12] = {40, 0, 0, 0, 80, 0, 0, 0, 120, 60, 60, 60};
    static const GLfloat sec_f[12] = {0.5f, 0.1f, 0.1f, 0.1f, 0.5f, 0.1f, 0.1f, 0.1f, 0.5f, 0.3f, 0.3f, 0.3f};
    glEnable(GL_COLOR_SUM);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, prim);
    glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, 0, sec_ub);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    glSecondaryColorPointer(3, GL_FLOAT, 0, sec_f);
    static const GLushort idx[4] = {3, 2, 1, 0};
    glPushMatrix();
    glTranslatef(0, 20, 0);
    glScalef(0.5f, 0.5f, 1);
    glDrawElements(GL_QUADS, 4, GL_UNSIGNED_SHORT, idx);
    glPopMatrix();
    glPointSize(3);
    glPushMatrix();
    glTranslatef(0, 22, 0);
    glDrawArrays(GL_POINTS, 0, 4);
    glDrawArrays(GL_LINE_LOOP, 0, 4);
    glPopMatrix();
    GLint v[3];
    glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_SIZE, &v[0]);
    glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_TYPE, &v[1]);
    glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_STRIDE, &v[2]);
    printf("array size %d type 0x%04x stride %d enabled %d\n", v[0], v[1], v[2], glIsEnabled(GL_SECONDARY_COLOR_ARRAY));
    glSecondaryColorPointer(4, GL_FLOAT, 0, sec_f);   /* size 4 is accepted; its 4th component unused */
    case_errors("glSecondaryColorPointer(size 4)");
    glPushMatrix();
    glTranslatef(40, 44, 0);
    glScalef(0.3f, 0.3f, 1);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 3);
    glPopMatrix();
    glSecondaryColorPointer(2, GL_FLOAT, 0, sec_f);
    case_errors("glSecondaryColorPointer(size 2)");
    glSecondaryColorPointer(3, GL_DOUBLE, -1, sec_f);
    case_errors("glSecondaryColorPointer(stride -1)");
    return case_finish();
}
