/* clause: GL 2.1 §2.12 user clip planes under a perspective projection and a rotated modelview: planes through the eye-space plane and the clip-space plane, with depth-tested, lit-free coloured geometry and all eight planes enabled at once */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1.5, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -3);
    glRotatef(30, 0, 1, 0);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int i = 0; i < 8; i++) {
        float a = i * 0.785398f;
        GLdouble eq[4] = {cosf(a), sinf(a), 0.1 * i, 0.85};
        glClipPlane(GL_CLIP_PLANE0 + i, eq);
        glEnable(GL_CLIP_PLANE0 + i);
    }
    glRotatef(-30, 0, 1, 0);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(-1.2f, -1.1f, 0.2f);
    glColor3f(0, 1, 0); glVertex3f(1.3f, -0.9f, -0.3f);
    glColor3f(0, 0, 1); glVertex3f(0.1f, 1.4f, 0.1f);
    glColor3f(1, 1, 0); glVertex3f(-1.4f, 0.9f, -0.4f);
    glColor3f(0, 1, 1); glVertex3f(1.1f, 1.2f, 0.4f);
    glColor3f(1, 0, 1); glVertex3f(0.2f, -1.3f, 0.0f);
    glEnd();
    GLdouble g[4];
    glGetClipPlane(GL_CLIP_PLANE5, g);
    printf("plane5 %.6g %.6g %.6g %.6g\n", g[0], g[1], g[2], g[3]);
    return case_finish();
}
