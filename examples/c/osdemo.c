/* osdemo-style scene: a lit torus, cone and sphere (immediate mode, two lights, specular,
 * depth test), rendered off-screen with OSMesa and written as a PAM image.
 * Usage: osdemo out.pam */
#include <math.h>
#include <GL/osmesa.h>
#include "common.h"

#define W 256
#define H 256

static void torus(float r, float R, int nsides, int rings)
{
    for (int i = 0; i < rings; i++) {
        float t0 = 2 * (float)M_PI * i / rings, t1 = 2 * (float)M_PI * (i + 1) / rings;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= nsides; j++) {
            float p = 2 * (float)M_PI * j / nsides;
            for (int k = 1; k >= 0; k--) {
                float t = k ? t1 : t0;
                float nx = cosf(p) * cosf(t), ny = cosf(p) * sinf(t), nz = sinf(p);
                glNormal3f(nx, ny, nz);
                glVertex3f((R + r * cosf(p)) * cosf(t), (R + r * cosf(p)) * sinf(t), r * sinf(p));
            }
        }
        glEnd();
    }
}

static void cone(float base, float height, int slices)
{
    float s = sqrtf(height * height + base * base);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < slices; i++) {
        float a0 = 2 * (float)M_PI * i / slices, a1 = 2 * (float)M_PI * (i + 1) / slices;
        float am = 0.5f * (a0 + a1);
        glNormal3f(cosf(am) * height / s, sinf(am) * height / s, base / s);
        glVertex3f(0, 0, height);
        glNormal3f(cosf(a0) * height / s, sinf(a0) * height / s, base / s);
        glVertex3f(base * cosf(a0), base * sinf(a0), 0);
        glNormal3f(cosf(a1) * height / s, sinf(a1) * height / s, base / s);
        glVertex3f(base * cosf(a1), base * sinf(a1), 0);
    }
    glEnd();
}

static void sphere(float r, int slices, int stacks)
{
    for (int i = 0; i < stacks; i++) {
        float p0 = (float)M_PI * i / stacks - (float)M_PI / 2, p1 = (float)M_PI * (i + 1) / stacks - (float)M_PI / 2;
        glBegin(GL_TRIANGLE_STRIP);
        for (int j = 0; j <= slices; j++) {
            float t = 2 * (float)M_PI * j / slices;
            glNormal3f(cosf(p1) * cosf(t), cosf(p1) * sinf(t), sinf(p1));
            glVertex3f(r * cosf(p1) * cosf(t), r * cosf(p1) * sinf(t), r * sinf(p1));
            glNormal3f(cosf(p0) * cosf(t), cosf(p0) * sinf(t), sinf(p0));
            glVertex3f(r * cosf(p0) * cosf(t), r * cosf(p0) * sinf(t), r * sinf(p0));
        }
        glEnd();
    }
}

static void render(void)
{
    GLfloat light_ambient[] = {0.0f, 0.0f, 0.0f, 1.0f};
    GLfloat light_diffuse[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat light_specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat light_position[] = {1.0f, 1.0f, 1.0f, 0.0f};
    GLfloat red_mat[] = {1.0f, 0.2f, 0.2f, 1.0f};
    GLfloat green_mat[] = {0.2f, 1.0f, 0.2f, 1.0f};
    GLfloat blue_mat[] = {0.2f, 0.2f, 1.0f, 1.0f};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};

    glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, light_diffuse);
    glLightfv(GL_LIGHT0, GL_SPECULAR, light_specular);
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.5, 2.5, -2.5, 2.5, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);

    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glPushMatrix();
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);

    glPushMatrix();
    glTranslatef(-0.75f, 0.5f, 0.0f);
    glRotatef(90.0f, 1.0f, 0.0f, 0.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red_mat);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    torus(0.275f, 0.85f, 20, 24);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-0.75f, -0.5f, 0.0f);
    glRotatef(270.0f, 1.0f, 0.0f, 0.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, green_mat);
    cone(1.0f, 2.0f, 24);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.75f, 0.0f, -1.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue_mat);
    sphere(1.0f, 24, 16);
    glPopMatrix();

    glPopMatrix();
    glFinish();
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s out.pam\n", argv[0]);
        return 1;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx) {
        fprintf(stderr, "OSMesaCreateContextExt failed\n");
        return 1;
    }
    GLubyte *buffer = malloc(W * H * 4);
    if (!OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "OSMesaMakeCurrent failed\n");
        return 1;
    }
    render();
    check_gl("osdemo");
    int r = write_pam(argv[1], buffer, W, H);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return r;
}
