/* Display lists and attribute stacks: a GLU sphere compiled once into a display list and called
 * at several places (glCallList, glCallLists with a list base), glPushAttrib/glPopAttrib around
 * state changes. Usage: lists out.pam */
#include <GL/osmesa.h>
#include "glu_compat.h"
#include "common.h"

#define W 200
#define H 150

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s out.pam\n", argv[0]);
        return 1;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    GLubyte *buffer = malloc(W * H * 4);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "OSMesa setup failed\n");
        return 1;
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-4, 4, -3, 3, -5, 5);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    GLfloat lpos[] = {1.0f, 1.0f, 2.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, lpos);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    GLuint base = glGenLists(3);
    GLUquadric *q = gluNewQuadric();
    glNewList(base, GL_COMPILE);
    gluSphere(q, 0.9, 24, 16);
    glEndList();
    glNewList(base + 1, GL_COMPILE);
    GLfloat red[] = {0.9f, 0.2f, 0.2f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    glCallList(base);
    glEndList();
    glNewList(base + 2, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0, 1);
    glVertex2f(-0.8f, -0.7f);
    glVertex2f(0.8f, -0.7f);
    glVertex2f(0.0f, 0.8f);
    glEnd();
    glEndList();

    glPushMatrix();
    glTranslatef(-2.5f, 1.3f, 0);
    glCallList(base + 1);
    glPopMatrix();

    glPushAttrib(GL_LIGHTING_BIT | GL_CURRENT_BIT);
    GLfloat green[] = {0.2f, 0.9f, 0.3f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, green);
    glShadeModel(GL_FLAT);
    glPushMatrix();
    glTranslatef(0.0f, 1.3f, 0);
    glCallList(base);
    glPopMatrix();
    glPopAttrib();

    glPushMatrix();
    glTranslatef(2.5f, 1.3f, 0);
    glCallList(base); /* smooth and red again after glPopAttrib */
    glPopMatrix();

    GLubyte offsets[] = {0, 2};
    glListBase(base + 1);
    glPushMatrix();
    glTranslatef(-1.2f, -1.5f, 0);
    glCallLists(1, GL_UNSIGNED_BYTE, offsets);
    glTranslatef(2.4f, 0, 0);
    glListBase(base);
    glCallLists(1, GL_UNSIGNED_BYTE, offsets + 1);
    glPopMatrix();

    gluDeleteQuadric(q);
    glDeleteLists(base, 3);
    glFinish();
    check_gl("lists");
    int r = write_pam(argv[1], buffer, W, H);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return r;
}
