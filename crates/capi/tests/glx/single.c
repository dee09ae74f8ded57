/* A single-buffered window: what glFlush shows, smooth-shaded and flat triangles. */
#include "common.h"

static void display(void)
{
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex2f(-0.9f, -0.9f);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex2f(0.9f, -0.8f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex2f(0.1f, 0.9f);
    glEnd();
    glShadeModel(GL_FLAT);
    glBegin(GL_QUADS);
    glColor3f(1.0f, 1.0f, 0.0f);
    glVertex2f(-0.8f, 0.3f); glVertex2f(-0.4f, 0.3f); glVertex2f(-0.4f, 0.8f); glVertex2f(-0.8f, 0.8f);
    glEnd();
    glFlush();
    ready();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE);
    glutInitWindowSize(128, 96);
    glutCreateWindow("single");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
