/* A double-buffered window with depth: a lit torus and sphere, shown by glutSwapBuffers. */
#include "common.h"

static void display(void)
{
    glClearColor(0.1f, 0.15f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    lit_scene(30.0f);
    glutSwapBuffers();
    ready();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(160, 120);
    glutCreateWindow("lit");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
