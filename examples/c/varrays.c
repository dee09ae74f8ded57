/* Vertex-array scene: glDrawArrays and glDrawElements (u8, u16 and u32 indices) with interleaved
 * float positions/normals, ubyte colours through GL_COLOR_MATERIAL, and glArrayElement inside
 * glBegin/glEnd. Usage: varrays out.pam */
#include <math.h>
#include <GL/osmesa.h>
#include "common.h"

#define W 200
#define H 160
#define N 24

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
    /* A fan-shaped disc: centre + N+1 rim vertices, interleaved position (3) + normal (3). */
    GLfloat pn[(N + 2) * 6];
    GLubyte col[(N + 2) * 4];
    pn[0] = 0; pn[1] = 0; pn[2] = 0.3f; pn[3] = 0; pn[4] = 0; pn[5] = 1;
    col[0] = 255; col[1] = 255; col[2] = 255; col[3] = 255;
    for (int i = 0; i <= N; i++) {
        float a = 2 * (float)M_PI * i / N;
        GLfloat *v = pn + (i + 1) * 6;
        v[0] = cosf(a); v[1] = sinf(a); v[2] = 0;
        v[3] = 0.6f * cosf(a); v[4] = 0.6f * sinf(a); v[5] = 0.8f;
        GLubyte *c = col + (i + 1) * 4;
        c[0] = (GLubyte)(127 + 127 * cosf(a)); c[1] = (GLubyte)(127 + 127 * sinf(a)); c[2] = 90; c[3] = 255;
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-3.2, 3.2, -2.4, 2.4, -5, 5);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    GLfloat lpos[] = {-1.0f, 1.0f, 2.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, lpos);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glVertexPointer(3, GL_FLOAT, 6 * sizeof(GLfloat), pn);
    glNormalPointer(GL_FLOAT, 6 * sizeof(GLfloat), pn + 3);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, col);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);

    glPushMatrix();
    glTranslatef(-1.9f, 1.1f, 0);
    glDrawArrays(GL_TRIANGLE_FAN, 0, N + 2);
    glPopMatrix();

    GLubyte i8[3 * N];
    GLushort i16[3 * N];
    GLuint i32[3 * N];
    for (int i = 0; i < N; i++) {
        i8[3 * i] = 0; i8[3 * i + 1] = (GLubyte)(i + 1); i8[3 * i + 2] = (GLubyte)(i + 2);
        i16[3 * i] = 0; i16[3 * i + 1] = (GLushort)(i + 1); i16[3 * i + 2] = (GLushort)(i + 2);
        i32[3 * i] = 0; i32[3 * i + 1] = (GLuint)(i + 1); i32[3 * i + 2] = (GLuint)(i + 2);
    }
    glPushMatrix();
    glTranslatef(0.2f, 1.1f, 0);
    glDrawElements(GL_TRIANGLES, 3 * N, GL_UNSIGNED_BYTE, i8);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(-1.9f, -1.1f, 0);
    glScalef(0.8f, 0.8f, 0.8f);
    glDrawElements(GL_TRIANGLES, 3 * N, GL_UNSIGNED_SHORT, i16);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.2f, -1.1f, 0);
    glRotatef(30, 0, 0, 1);
    glDrawElements(GL_TRIANGLES, 3 * N, GL_UNSIGNED_INT, i32);
    glPopMatrix();

    /* Client attribute stack: bogus pointers and enables inside push/pop, the arrays above after. */
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glVertexPointer(2, GL_FLOAT, 0, i32);
    glDisableClientState(GL_NORMAL_ARRAY);
    glPopClientAttrib();
    glPushMatrix();
    glTranslatef(-0.9f, 0.0f, 0.5f);
    glScalef(0.35f, 0.35f, 0.35f);
    glDrawArrays(GL_TRIANGLE_FAN, 0, N + 2);
    glPopMatrix();

    /* glInterleavedArrays(GL_N3F_V3F): one quad, normals first. */
    const GLfloat nv[] = {0, 0, 1, 1.2f, -0.5f, 0.4f,  0.5f, 0, 0.85f, 1.9f, -0.5f, 0.4f,
                          0.5f, 0.5f, 0.7f, 1.9f, 0.3f, 0.4f,  0, 0.5f, 0.85f, 1.2f, 0.3f, 0.4f};
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glInterleavedArrays(GL_N3F_V3F, 0, nv);
    glColor3f(0.3f, 0.6f, 0.9f);
    glDrawArrays(GL_QUADS, 0, 4);
    glPopClientAttrib();

    glDisableClientState(GL_COLOR_ARRAY);
    glColor3f(0.9f, 0.9f, 0.9f);
    glPushMatrix();
    glTranslatef(2.3f, 0.0f, 0);
    glScalef(0.7f, 0.7f, 0.7f);
    glBegin(GL_TRIANGLE_FAN);
    for (int i = 0; i < N + 2; i += 1)
        glArrayElement(i);
    glEnd();
    glPopMatrix();

    glFinish();
    check_gl("varrays");
    int r = write_pam(argv[1], buffer, W, H);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return r;
}
