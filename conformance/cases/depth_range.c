/* clause: GL 2.1 §2.11.1 glDepthRange(n,f) maps z_ndc to n + (f-n)(z+1)/2; depth read back as text; mesa-behaviour.md §3 depth */
#include "case.h"
int main(int argc, char **argv) {
    static const double ranges[4][2] = {{0, 1}, {0.25, 0.75}, {1, 0}, {0.5, 0.5}};
    case_begin(argc, argv, 32, 32);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    for (int r = 0; r < 4; r++) {
        glDepthRange(ranges[r][0], ranges[r][1]);
        GLfloat dr[2];
        glGetFloatv(GL_DEPTH_RANGE, dr);
        printf("GL_DEPTH_RANGE %g %g\n", dr[0], dr[1]);
        glClear(GL_DEPTH_BUFFER_BIT);
        glBegin(GL_TRIANGLE_STRIP);
        glColor3f(r / 3.0f, 1, 0);
        glVertex3f(-1, -1, -1); glVertex3f(1, -1, 1); glVertex3f(-1, 1, -1); glVertex3f(1, 1, 1);
        glEnd();
        for (int x = 0; x < 32; x += 8) {
            GLuint zi;
            GLfloat zf;
            glReadPixels(x, 16, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &zi);
            glReadPixels(x, 16, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &zf);
            printf("  x %2d: depth uint 0x%08x float %.7f\n", x, zi, zf);
        }
    }
    return case_finish();
}
