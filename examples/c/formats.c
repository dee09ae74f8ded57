/* One lit, smooth-shaded scene rendered into each OSMesa buffer format/type pair Mesa accepts;
 * the raw buffers are written one after another to argv[1], preceded by a line naming each.
 * Usage: formats out.bin */
#include <math.h>
#include <string.h>
#include <GL/osmesa.h>
#include "common.h"

#define W 64
#define H 48

static void scene(void)
{
    GLfloat pos[] = {0.5f, 1.0f, 1.0f, 0.0f};
    GLfloat spec[] = {1, 1, 1, 1};
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.6, 1.6, -1.2, 1.2, -2, 2);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 20);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int i = 0; i < 12; i++) {
        float p0 = (float)M_PI * i / 12 - (float)M_PI / 2, p1 = (float)M_PI * (i + 1) / 12 - (float)M_PI / 2;
        glBegin(GL_TRIANGLE_STRIP);
        for (int j = 0; j <= 20; j++) {
            float t = 2 * (float)M_PI * j / 20;
            glColor3f(0.5f + 0.5f * cosf(t), 0.6f, 0.5f + 0.5f * sinf(t));
            glNormal3f(cosf(p1) * cosf(t), cosf(p1) * sinf(t), sinf(p1));
            glVertex3f(cosf(p1) * cosf(t), cosf(p1) * sinf(t), sinf(p1));
            glNormal3f(cosf(p0) * cosf(t), cosf(p0) * sinf(t), sinf(p0));
            glVertex3f(cosf(p0) * cosf(t), cosf(p0) * sinf(t), sinf(p0));
        }
        glEnd();
    }
    glFinish();
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s out.bin\n", argv[0]);
        return 1;
    }
    FILE *f = fopen(argv[1], "wb");
    const struct { GLenum fmt, type; const char *name; int bpp; } pairs[] = {
        {OSMESA_RGBA, GL_UNSIGNED_BYTE, "RGBA/UNSIGNED_BYTE", 4},
        {OSMESA_BGRA, GL_UNSIGNED_BYTE, "BGRA/UNSIGNED_BYTE", 4},
        {OSMESA_ARGB, GL_UNSIGNED_BYTE, "ARGB/UNSIGNED_BYTE", 4},
        {OSMESA_RGB, GL_UNSIGNED_BYTE, "RGB/UNSIGNED_BYTE", 3},
        {OSMESA_RGBA, GL_UNSIGNED_SHORT, "RGBA/UNSIGNED_SHORT", 8},
        {OSMESA_RGBA, GL_FLOAT, "RGBA/FLOAT", 16},
        {OSMESA_RGB, GL_FLOAT, "RGB/FLOAT", 12},
        {OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5, "RGB_565/UNSIGNED_SHORT_5_6_5", 2},
    };
    for (unsigned i = 0; i < sizeof pairs / sizeof pairs[0]; i++) {
        OSMesaContext c = OSMesaCreateContextExt(pairs[i].fmt, 16, 0, 0, NULL);
        size_t n = (size_t)W * H * pairs[i].bpp;
        unsigned char *buf = calloc(n, 1);
        if (!c || !OSMesaMakeCurrent(c, buf, pairs[i].type, W, H)) {
            fprintf(stderr, "%s: setup failed\n", pairs[i].name);
            return 1;
        }
        scene();
        check_gl(pairs[i].name);
        fprintf(f, "%s %d %d %d\n", pairs[i].name, W, H, pairs[i].bpp);
        fwrite(buf, 1, n, f);
        OSMesaDestroyContext(c);
        free(buf);
    }
    return fclose(f) != 0;
}
