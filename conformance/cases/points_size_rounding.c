/* clause: GL 2.1 §3.3 non-integer point sizes: llvmpipe rounds half down, minimum 1; size state queries; mesa-behaviour.md §4.4 */
#include "case.h"
int main(int argc, char **argv) {
    static const float sizes[8] = {0.3f, 1.5f, 1.51f, 2.5f, 2.6f, 3.49f, 3.5f, 4.5f};
    case_begin(argc, argv, 96, 16);
    case_window_ortho();
    glColor3f(1, 1, 1);
    for (int i = 0; i < 8; i++) {
        glPointSize(sizes[i]);
        GLfloat q;
        glGetFloatv(GL_POINT_SIZE, &q);
        printf("GL_POINT_SIZE %g\n", q);
        glBegin(GL_POINTS);
        glVertex2f(6.3f + 11 * i, 8.2f);
        glEnd();
    }
    GLfloat range[2], gran;
    glGetFloatv(GL_POINT_SIZE_RANGE, range);
    glGetFloatv(GL_POINT_SIZE_GRANULARITY, &gran);
    printf("GL_POINT_SIZE_RANGE %g %g granularity %g\n", range[0], range[1], gran);
    return case_finish();
}
