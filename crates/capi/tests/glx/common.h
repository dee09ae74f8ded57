/* What the Xvfb window tests share: after the last frame a program waits for GL and X
 * (glXWaitGL, glXWaitX), prints "ready 0x<window>" and sleeps until the test, having grabbed
 * the window with xwd, kills it. */
#include <GL/freeglut.h>
#include <GL/glx.h>
#include <stdio.h>
#include <unistd.h>

static inline void ready(void)
{
    glXWaitGL();
    glXWaitX();
    printf("ready 0x%lx\n", (unsigned long)glXGetCurrentDrawable());
    fflush(stdout);
    for (;;)
        pause();
}

static inline void lit_scene(float angle)
{
    static const GLfloat pos[] = {2.0f, 3.0f, 4.0f, 0.0f};
    static const GLfloat diffuse[] = {0.9f, 0.6f, 0.3f, 1.0f};
    static const GLfloat specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.75, 0.75, 2.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 32.0f);
    glTranslatef(0.0f, 0.0f, -5.0f);
    glRotatef(angle, 0.3f, 1.0f, 0.2f);
    glutSolidTorus(0.35, 1.0, 16, 24);
    glTranslatef(0.0f, 0.0f, 0.0f);
    glutSolidSphere(0.5, 20, 14);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
}
