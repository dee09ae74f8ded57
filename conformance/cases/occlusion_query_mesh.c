/* clause: GL 1.5 §4.1.6.1 GL_SAMPLES_PASSED over a depth-tested mesh drawn with glDrawElements (many small triangles, rasterized in bands on the worker threads), a textured quad and a blended one, each counted by its own query, the queries nested in time with unrelated draws between them */
#define GL_GLEXT_PROTOTYPES
#include "case.h"
#include <GL/glext.h>
#include <math.h>
#define N 24
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 96);
    static GLfloat pos[(N + 1) * (N + 1) * 3];
    static GLuint idx[N * N * 6];
    for (int j = 0; j <= N; j++)
        for (int i = 0; i <= N; i++) {
            GLfloat *p = pos + 3 * (j * (N + 1) + i);
            p[0] = -0.9f + 1.8f * i / N; p[1] = -0.9f + 1.8f * j / N;
            p[2] = 0.4f * sinf(7.0f * p[0]) * cosf(5.0f * p[1]);
        }
    int k = 0;
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++) {
            GLuint a = j * (N + 1) + i, b = a + 1, c = a + N + 1, d = c + 1;
            idx[k++] = a; idx[k++] = b; idx[k++] = c; idx[k++] = b; idx[k++] = d; idx[k++] = c;
        }
    GLuint q[3]; glGenQueries(3, q);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0, 0, 0, 1); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnableClientState(GL_VERTEX_ARRAY); glVertexPointer(3, GL_FLOAT, 0, pos);
    glColor3f(0.8f, 0.5f, 0.2f);
    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    glDrawElements(GL_TRIANGLES, k, GL_UNSIGNED_INT, idx);
    glColor3f(0.2f, 0.5f, 0.8f);
    glRotatef(90, 0, 0, 1);
    glDrawElements(GL_TRIANGLES, k, GL_UNSIGNED_INT, idx);
    glEndQuery(GL_SAMPLES_PASSED);
    glLoadIdentity();
    glRectf(-1, -1, -0.95f, 1); /* not counted */
    GLubyte tex[4 * 4 * 4];
    for (int i = 0; i < 64; i++) tex[i] = (GLubyte)(i * 37);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_ALPHA_TEST); glAlphaFunc(GL_GREATER, 0.5f);
    glBeginQuery(GL_SAMPLES_PASSED, q[1]);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(-0.7f, -0.7f, -0.1f); glTexCoord2f(1, 0); glVertex3f(0.7f, -0.7f, -0.1f);
    glTexCoord2f(1, 1); glVertex3f(0.7f, 0.7f, 0.2f); glTexCoord2f(0, 1); glVertex3f(-0.7f, 0.7f, 0.2f);
    glEnd();
    glEndQuery(GL_SAMPLES_PASSED);
    glDisable(GL_ALPHA_TEST); glDisable(GL_TEXTURE_2D);
    glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBeginQuery(GL_SAMPLES_PASSED, q[2]);
    glColor4f(1, 1, 1, 0.5f); glRectf(-0.3f, -0.3f, 0.95f, 0.95f);
    glEndQuery(GL_SAMPLES_PASSED);
    GLuint r;
    for (int i = 0; i < 3; i++) { glGetQueryObjectuiv(q[i], GL_QUERY_RESULT, &r); printf("query %d: %u\n", i, r); }
    return case_finish();
}
