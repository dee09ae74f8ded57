/* clause: GL 2.1 §2.14.1 lighting happens in eye space: the projection matrix changes neither the stored light position nor the lit colours (same cells under two projections); mesa-behaviour.md §1.1, §2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    glClearColor(0.25f, 0.25f, 0.25f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 5.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    lc_light4(GL_LIGHT0, GL_POSITION, 0.5f, 0.5f, -1.0f, 1); /* set while a perspective projection is current */
    GLfloat v[4];
    glGetLightfv(GL_LIGHT0, GL_POSITION, v);
    lc_print("position", v, 4);
    /* left half: perspective; right half: orthographic; the same eye-space triangle fan around (0,0,-3) */
    for (int k = 0; k < 2; k++) {
        glViewport(32 * k, 0, 32, 32);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        if (k == 0) glFrustum(-0.4, 0.4, -0.4, 0.4, 1, 10);
        else glOrtho(-1.2, 1.2, -1.2, 1.2, 1, 10);
        glMatrixMode(GL_MODELVIEW);
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < 8; i++) {
            double a0 = 2 * M_PI * i / 8, a1 = 2 * M_PI * (i + 1) / 8;
            glNormal3f(0, 0, 1);
            glVertex3f((float)cos(a0), (float)sin(a0), -3);
            glVertex3f((float)cos(a1), (float)sin(a1), -3);
            glNormal3f((float)cos(a0 + M_PI / 8) * 0.5f, (float)sin(a0 + M_PI / 8) * 0.5f, 0.866f);
            glVertex3f((float)cos(a0 + M_PI / 8) * 0.5f, (float)sin(a0 + M_PI / 8) * 0.5f, -3);
        }
        glEnd();
    }
    return case_finish();
}
