/* An idle-driven animation: each idle call advances the angle and redraws; at frame 3 the
 * window is resized (the next frames follow the new size); frame 6 is grabbed. */
#include "common.h"

static int frame;
static int width = 140, height = 100;

static void reshape(int w, int h)
{
    width = w;
    height = h;
    glViewport(0, 0, w, h);
}

static void display(void)
{
    glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    lit_scene(15.0f * frame);
    glutSwapBuffers();
    if (frame == 6 && width == 180)
        ready();
}

static void idle(void)
{
    if (frame == 3)
        glutReshapeWindow(180, 120);
    if (frame < 6)
        frame++;
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(140, 100);
    glutCreateWindow("idle");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
