/* clause: GL 2.1 §3.3.1 GL_POINT_SMOOTH: llvmpipe's antialiased points (draw_pipe_aapoint: radius, coverage alpha with Mesa 22.3's inverted rim selection) at several sizes, blended and unblended, with point-size attenuation; docs/mesa-findings.md "Smooth points" */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 48);
    case_window_ortho();
    glClearColor(0.1f, 0.1f, 0.3f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_POINT_SMOOTH);
    static const float sz[8] = {1, 1.5f, 2, 3, 4.5f, 6, 9.3f, 13};
    for (int b = 0; b < 2; b++) {
        if (b) {
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        }
        for (int i = 0; i < 8; i++) {
            glPointSize(sz[i]);
            glBegin(GL_POINTS);
            glColor4f(1, 0.8f - 0.1f * i, 0.2f, b ? 0.7f : 0.5f);
            glVertex2f(5.3f + 11.4f * i, 6.6f + 16 * b);
            glEnd();
        }
    }
    case_print_pixel(74, 6);
    case_print_pixel(76, 8);
    case_print_pixel(86, 22);
    case_print_pixel(91, 22);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, (GLfloat[3]){0.1f, 0.05f, 0});
    glPointSize(10);
    glBegin(GL_POINTS);
    for (int i = 0; i < 6; i++) {
        glColor4f(0.2f, 1, 0.5f, 0.9f);
        glVertex3f(8.4f + 16.1f * i, 38.2f, -0.15f * i);
    }
    glEnd();
    printf("GL_POINT_SMOOTH %d\n", glIsEnabled(GL_POINT_SMOOTH));
    return case_finish();
}
