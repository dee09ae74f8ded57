/* clause: GL 2.1 §3.3 point parameters (GL 1.4): GL_POINT_DISTANCE_ATTENUATION with |z_eye| as the distance, GL_POINT_SIZE_MIN/MAX clamps, under a perspective projection; docs/mesa-findings.md "Point parameters" */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.5, 1.5, -1, 1, 1, 30);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClear(GL_COLOR_BUFFER_BIT);
    static const GLfloat att[3][3] = {{0, 0.5f, 0}, {1, 0, 0.02f}, {0.2f, 0.1f, 0.01f}};
    glPointSize(12);
    for (int a = 0; a < 3; a++) {
        glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att[a]);
        glPointParameterf(GL_POINT_SIZE_MIN, a == 2 ? 3.5f : 0);
        glPointParameterf(GL_POINT_SIZE_MAX, a == 1 ? 7.25f : 255);
        glBegin(GL_POINTS);
        for (int i = 0; i < 6; i++) {
            glColor3f(1 - 0.15f * i, 0.3f * a, 0.15f * i);
            float z = -1.5f - 2.1f * i;
            glVertex3f((-1.2f + 0.45f * i) * -z / 1.0f * 0.9f, (0.6f - 0.6f * a) * -z, z);
        }
        glEnd();
    }
    GLfloat v[3];
    glGetFloatv(GL_POINT_DISTANCE_ATTENUATION, v);
    printf("attenuation %g %g %g\n", v[0], v[1], v[2]);
    glGetFloatv(GL_POINT_SIZE_MIN, v);
    glGetFloatv(GL_POINT_SIZE_MAX, v + 1);
    glGetFloatv(GL_POINT_FADE_THRESHOLD_SIZE, v + 2);
    printf("min %g max %g fade %g\n", v[0], v[1], v[2]);
    return case_finish();
}
