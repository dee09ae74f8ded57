/* clause: GL 1.4 §3.10 GL_FOG_COORD_SRC = GL_FOG_COORD: the fog coordinate is |glFogCoord| per vertex, interpolated perspective-correctly; back to GL_FRAGMENT_DEPTH; docs/mesa-findings.md "Fog" */
#include "case.h"
#include <GL/glext.h>
typedef void (*fogcoordf_t)(GLfloat);
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glClearColor(0.0f, 0.2f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    fogcoordf_t fogcoord = (fogcoordf_t)OSMesaGetProcAddress("glFogCoordf");
    glEnable(GL_FOG);
    GLfloat fc[4] = {1.0f, 0.2f, 0.9f, 1.0f};
    glFogfv(GL_FOG_COLOR, fc);
    glFogi(GL_FOG_MODE, GL_LINEAR); glFogf(GL_FOG_START, 0.0f); glFogf(GL_FOG_END, 4.0f);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    glBegin(GL_TRIANGLES);
    glColor3f(0.1f, 0.5f, 1.0f);
    fogcoord(0.0f); glVertex3f(-1.8f, -1.8f, -2.0f);
    fogcoord(-3.5f); glVertex3f(1.8f, -1.8f, -4.0f);      /* |−3.5| */
    fogcoord(2.0f); glVertex3f(0.0f, 0.5f, -3.0f);
    glEnd();
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 1.0f, 0.2f);
    glVertex3f(-1.5f, 0.4f, -1.5f); glVertex3f(1.5f, 0.4f, -3.5f); glVertex3f(0.0f, 1.8f, -2.0f);
    glEnd();
    GLint src; glGetIntegerv(GL_FOG_COORD_SRC, &src); printf("GL_FOG_COORD_SRC 0x%x\n", src);
    GLfloat c; glGetFloatv(GL_CURRENT_FOG_COORD, &c); printf("GL_CURRENT_FOG_COORD %.9g\n", c);
    return case_finish();
}
