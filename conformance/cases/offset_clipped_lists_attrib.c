/* clause: GL 2.1 §3.5.5, §5.4, §6.1 polygon offset on triangles clipped by the near plane and a user plane (each piece its own slope), in display lists, under glPushAttrib(GL_POLYGON_BIT | GL_ENABLE_BIT), with many triangles in one draw; depth as text */
#include "offset.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glPolygonOffset(2, 3);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glEndList();
    glCallList(l);
    glPushAttrib(GL_POLYGON_BIT);
    glPolygonOffset(-8, 0.5f);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPopAttrib();
    glClipPlane(GL_CLIP_PLANE0, (GLdouble[4]){1, 0.2, 0, 0.3});
    glEnable(GL_CLIP_PLANE0);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(-1.5f, -1.2f, -0.5f);
    glColor3f(0, 1, 0); glVertex3f(2.0f, -1.6f, -6.0f);
    glColor3f(0, 0, 1); glVertex3f(-0.3f, 2.1f, -3.0f);
    glEnd();
    glDisable(GL_CLIP_PLANE0);
    /* A strip of many small triangles (the queued path). */
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 40; i++) {
        glColor3f(0.02f * i, 1, 1);
        glVertex3f(-0.9f + 0.045f * i, -0.9f + 0.12f * (i & 1), -2 - 0.05f * i);
    }
    glEnd();
    for (int y = 4; y < 64; y += 4)
        for (int x = 3; x < 64; x += 4) offset_print_depth(x, y);
    GLfloat f, u;
    glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &f);
    glGetFloatv(GL_POLYGON_OFFSET_UNITS, &u);
    printf("factor %g units %g fill %d\n", f, u, glIsEnabled(GL_POLYGON_OFFSET_FILL));
    return case_finish();
}
