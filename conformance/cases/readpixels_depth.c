/* clause: GL 2.1 §4.3.2 glReadPixels(GL_DEPTH_COMPONENT) as GL_FLOAT, GL_UNSIGNED_INT, GL_UNSIGNED_SHORT; depth stored as round(z·(2^24-1)); mesa-behaviour.md §3 depth */
#include "case.h"
int main(int argc, char **argv) {
    static const float zs[6] = {-1, -0.5f, 0, 0.25f, 0.5f, 1};
    case_begin(argc, argv, 12, 2);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glClearDepth(0.75);
    glClear(GL_DEPTH_BUFFER_BIT);
    case_window_ortho();
    for (int i = 0; i < 6; i++) {
        glBegin(GL_TRIANGLE_STRIP);
        glVertex3f(2.0f * i, 0, -zs[i]); glVertex3f(2.0f * i + 2, 0, -zs[i]);
        glVertex3f(2.0f * i, 1, -zs[i]); glVertex3f(2.0f * i + 2, 1, -zs[i]);
        glEnd();
    }
    for (int i = 0; i < 6; i++) {
        GLfloat f;
        GLuint u;
        GLushort s;
        glReadPixels(2 * i, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &f);
        glReadPixels(2 * i, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &u);
        glReadPixels(2 * i, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, &s);
        printf("z_ndc %5.2f: float %.8f uint 0x%08x ushort 0x%04x\n", zs[i], f, u, s);
    }
    GLfloat f;
    glReadPixels(0, 1, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &f);
    printf("cleared (0.75): %.8f\n", f);
    return case_finish();
}
