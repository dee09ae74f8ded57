/* GLU quadrics scene: gluSphere, gluCylinder and gluDisk (GLU issues the gl* calls itself, so
 * they must reach the same context), one positional spot light with attenuation, smooth and
 * flat shading. Usage: quadrics out.pam */
#include <GL/osmesa.h>
#include "glu_compat.h"
#include "common.h"

#define W 256
#define H 256

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s out.pam\n", argv[0]);
        return 1;
    }
    OSMesaContext ctx = OSMesaCreateContext(OSMESA_RGBA, NULL);
    GLubyte *buffer = malloc(W * H * 4);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "OSMesa setup failed\n");
        return 1;
    }
    GLfloat pos[] = {2.0f, 3.0f, 4.0f, 1.0f};
    GLfloat spec[] = {0.8f, 0.8f, 0.8f, 1.0f};
    GLfloat amb[] = {0.15f, 0.15f, 0.15f, 1.0f};
    GLfloat gold[] = {0.9f, 0.7f, 0.2f, 1.0f};
    GLfloat teal[] = {0.2f, 0.7f, 0.7f, 1.0f};
    GLfloat grey[] = {0.6f, 0.6f, 0.6f, 1.0f};

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.5, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_SPECULAR, spec);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.05f);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    GLUquadric *q = gluNewQuadric();
    gluQuadricNormals(q, GLU_SMOOTH);

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, gold);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    glPushMatrix();
    glTranslatef(-1.1f, 0.3f, 0.0f);
    gluSphere(q, 0.9, 32, 24);
    glPopMatrix();

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, teal);
    glPushMatrix();
    glTranslatef(1.1f, -0.6f, 0.0f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    gluCylinder(q, 0.6, 0.3, 1.6, 24, 4);
    glTranslatef(0.0f, 0.0f, 1.6f);
    gluDisk(q, 0.0, 0.3, 24, 1);
    glPopMatrix();

    glShadeModel(GL_FLAT);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, grey);
    glPushMatrix();
    glTranslatef(0.0f, -1.2f, 0.0f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    gluDisk(q, 0.5, 2.6, 32, 3);
    glPopMatrix();

    gluDeleteQuadric(q);
    glFinish();
    check_gl("quadrics");
    int r = write_pam(argv[1], buffer, W, H);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return r;
}
