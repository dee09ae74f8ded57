/* A window with a subwindow, each with its own context: the grab of the main window shows
 * both. */
#include "common.h"

static int main_win, sub_win, drawn;

static void done(void)
{
    if (++drawn == 2) {
        glutSetWindow(main_win);
        ready();
    }
}

static void display_main(void)
{
    glClearColor(0.0f, 0.25f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    lit_scene(60.0f);
    glutSwapBuffers();
    done();
}

static void display_sub(void)
{
    glClearColor(0.6f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(0.0f, 0.0f);
    glColor3f(0.0f, 0.5f, 1.0f); glVertex2f(-0.8f, -0.8f);
    glColor3f(0.5f, 1.0f, 0.0f); glVertex2f(0.8f, -0.7f);
    glColor3f(1.0f, 0.0f, 0.5f); glVertex2f(0.7f, 0.8f);
    glEnd();
    glutSwapBuffers();
    done();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(200, 150);
    main_win = glutCreateWindow("subwindow");
    glutDisplayFunc(display_main);
    sub_win = glutCreateSubWindow(main_win, 110, 10, 80, 60);
    glutDisplayFunc(display_sub);
    glutMainLoop();
    return 0;
}
