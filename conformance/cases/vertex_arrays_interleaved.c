/* clause: GL 2.1 §2.8 glInterleavedArrays (GL_C4UB_V2F, GL_C3F_V3F) and client-state queries */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    struct { GLubyte c[4]; GLfloat v[2]; } a[4] = {
        {{255, 0, 0, 255}, {3.2f, 3.1f}}, {{0, 255, 0, 255}, {30.4f, 5.3f}},
        {{0, 0, 255, 255}, {4.1f, 29.6f}}, {{255, 255, 255, 255}, {28.8f, 31.2f}}};
    glInterleavedArrays(GL_C4UB_V2F, 0, a);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    GLfloat b[4][6] = {{1, 0.5f, 0, 34.2f, 34.1f, 0}, {0, 0.5f, 1, 61.3f, 36.2f, 0}, {0.5f, 1, 0.5f, 47.7f, 60.6f, 0}, {1, 1, 1, 35.5f, 58.4f, 0}};
    glInterleavedArrays(GL_C3F_V3F, 0, b);
    glDrawArrays(GL_POLYGON, 0, 4);
    printf("vertex array %d colour array %d normal array %d\n", glIsEnabled(GL_VERTEX_ARRAY), glIsEnabled(GL_COLOR_ARRAY), glIsEnabled(GL_NORMAL_ARRAY));
    GLint size, type, stride;
    glGetIntegerv(GL_VERTEX_ARRAY_SIZE, &size);
    glGetIntegerv(GL_VERTEX_ARRAY_TYPE, &type);
    glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, &stride);
    printf("GL_VERTEX_ARRAY size %d type 0x%04x stride %d\n", size, type, stride);
    case_errors("interleaved");
    return case_finish();
}
