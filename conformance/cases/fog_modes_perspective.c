/* clause: GL 2.1 §3.10 fog: LINEAR, EXP and EXP2 on perspective triangles, eye |z| per vertex interpolated per fragment; docs/mesa-findings.md "Fog" */
#include "case.h"
static void quad_row(float y, float z0, float z1) {
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.8f, 0.2f); glVertex3f(-3.0f, y, z0);
    glColor3f(0.2f, 0.9f, 1.0f); glVertex3f(3.0f, y, z1);
    glColor3f(0.9f, 0.3f, 0.6f); glVertex3f(3.0f, y + 1.2f, z1);
    glColor3f(0.4f, 1.0f, 0.4f); glVertex3f(-3.0f, y + 1.2f, z0);
    glEnd();
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 96);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-1, 1, -1, 1, 1, 30);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_FOG);
    GLfloat fc[4] = {0.5f, 0.6f, 0.7f, 1.0f};
    glFogfv(GL_FOG_COLOR, fc);
    glFogi(GL_FOG_MODE, GL_LINEAR); glFogf(GL_FOG_START, 2.0f); glFogf(GL_FOG_END, 14.0f);
    quad_row(-2.6f, -2.0f, -16.0f);
    glFogi(GL_FOG_MODE, GL_EXP); glFogf(GL_FOG_DENSITY, 0.15f);
    quad_row(-1.0f, -2.5f, -12.0f);
    glFogi(GL_FOG_MODE, GL_EXP2); glFogf(GL_FOG_DENSITY, 0.11f);
    quad_row(0.6f, -3.0f, -20.0f);
    glShadeModel(GL_FLAT);
    glFogi(GL_FOG_MODE, GL_LINEAR); glFogf(GL_FOG_START, 0.0f); glFogf(GL_FOG_END, 10.0f);
    quad_row(2.0f, -4.0f, -9.0f);
    GLfloat v[4]; glGetFloatv(GL_FOG_COLOR, v); case_print4f("GL_FOG_COLOR", v);
    GLint m; glGetIntegerv(GL_FOG_MODE, &m); printf("GL_FOG_MODE 0x%x\n", m);
    glGetFloatv(GL_FOG_DENSITY, v); printf("GL_FOG_DENSITY %.9g\n", v[0]);
    return case_finish();
}
