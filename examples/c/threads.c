/* Two threads, two OSMesa contexts, two different scenes rendered at the same time.
 * Usage: threads a.pam b.pam */
#include <math.h>
#include <pthread.h>
#include <GL/osmesa.h>
#include "common.h"

#define W 128
#define H 128

struct job {
    const char *path;
    int scene;
    int status;
};

static void *run(void *arg)
{
    struct job *j = arg;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    GLubyte *buf = malloc(W * H * 4);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        j->status = 1;
        return NULL;
    }
    for (int frame = 0; frame < 20; frame++) {
        if (OSMesaGetCurrentContext() != ctx) {
            j->status = 3;
            return NULL;
        }
        glClearColor(j->scene ? 0.3f : 0.0f, 0.0f, j->scene ? 0.0f : 0.3f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glRotatef(j->scene ? 25.0f : -40.0f, 0, 0, 1);
        if (j->scene) {
            GLfloat pos[] = {0.5f, 0.5f, 1.0f, 0.0f};
            glLightfv(GL_LIGHT0, GL_POSITION, pos);
            glEnable(GL_LIGHTING);
            glEnable(GL_LIGHT0);
        }
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < 6; i++) {
            float a = 2 * (float)M_PI * i / 6;
            glColor3f(1.0f, 0.5f + 0.08f * i, 0.2f);
            glNormal3f(0.3f * cosf(a), 0.3f * sinf(a), 1.0f);
            glVertex3f(0, 0, 0);
            glVertex3f(0.8f * cosf(a), 0.8f * sinf(a), -0.5f);
            glVertex3f(0.8f * cosf(a + 1.0f), 0.8f * sinf(a + 1.0f), -0.5f);
        }
        glEnd();
        glFinish();
    }
    j->status = write_pam(j->path, buf, W, H) || glGetError() != GL_NO_ERROR ? 2 : 0;
    OSMesaDestroyContext(ctx);
    free(buf);
    return NULL;
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s a.pam b.pam\n", argv[0]);
        return 1;
    }
    struct job a = {argv[1], 0, -1}, b = {argv[2], 1, -1};
    pthread_t ta, tb;
    pthread_create(&ta, NULL, run, &a);
    pthread_create(&tb, NULL, run, &b);
    pthread_join(ta, NULL);
    pthread_join(tb, NULL);
    if (a.status || b.status) {
        fprintf(stderr, "thread status %d %d\n", a.status, b.status);
        return 1;
    }
    return 0;
}
