/* clause: GL 2.1 §3.10 fog applies to points and lines; GL_FLAT does not flatten the fog coordinate (it stays interpolated); docs/mesa-findings.md "Fog" */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glClearColor(0.0f, 0.0f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-1, 1, -1, 1, 1, 20);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glEnable(GL_FOG);
    GLfloat fc[4] = {0.9f, 0.9f, 0.9f, 1.0f};
    glFogfv(GL_FOG_COLOR, fc);
    glFogi(GL_FOG_MODE, GL_EXP2); glFogf(GL_FOG_DENSITY, 0.18f);
    glLineWidth(2.0f);
    glBegin(GL_LINES);
    for (int i = 0; i < 8; i++) {
        glColor3f(1.0f, 0.1f * i, 0.0f);
        glVertex3f(-2.0f, -1.6f + 0.4f * i, -2.0f);
        glVertex3f(2.0f, -1.6f + 0.4f * i, -2.0f - 2.0f * i);
    }
    glEnd();
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i < 10; i++) { glColor3f(0.0f, 1.0f, 0.2f * i); glVertex3f(-1.5f + 0.35f * i, 1.3f, -1.5f - 1.3f * i); }
    glEnd();
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex3f(-2.0f, -2.0f, -2.2f);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex3f(2.0f, -2.0f, -9.0f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex3f(2.0f, -1.0f, -9.0f);
    glEnd();
    glBegin(GL_LINES);
    glColor3f(1.0f, 1.0f, 0.0f); glVertex3f(-2.0f, 1.8f, -2.0f);
    glColor3f(0.0f, 1.0f, 1.0f); glVertex3f(2.0f, 1.8f, -14.0f);
    glEnd();
    return case_finish();
}
