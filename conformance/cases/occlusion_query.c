/* clause: GL 1.5 §4.1.6.1 occlusion queries: names, glBeginQuery/glEndQuery and their errors, GL_SAMPLES_PASSED counts of triangles, a rectangle, lines, points, glDrawPixels and glBitmap fragments, fragments killed by the stencil, alpha and depth tests and kept with the colour and depth masks off, deleting the active query, queries in display lists; docs/mesa-findings.md "Occlusion queries" (probe docs/probes/occlusion/p_occlusion.c) */
#define GL_GLEXT_PROTOTYPES
#include "case.h"
#include <GL/glext.h>
static void e(const char *w) { printf("%-40s 0x%04x\n", w, glGetError()); }
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    GLuint q[3] = {0}; GLint v = -7; GLuint u = 7;
    glGenQueries(-1, q); e("gen -1");
    glGenQueries(3, q); e("gen 3"); printf("names %u %u %u\n", q[0], q[1], q[2]);
    printf("is before begin %d\n", glIsQuery(q[0]));
    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &v); e("counter bits"); printf("bits %d\n", v);
    v = -7; glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v); e("current none"); printf("current %d\n", v);
    v = -7; glGetQueryiv(0x1234, GL_CURRENT_QUERY, &v); e("iv bad target"); printf("v %d\n", v);
    v = -7; glGetQueryiv(GL_SAMPLES_PASSED, 0x1234, &v); e("iv bad pname"); printf("v %d\n", v);
    glBeginQuery(0x1234, q[0]); e("begin bad target");
    glBeginQuery(GL_SAMPLES_PASSED, 0); e("begin id 0");
    glEndQuery(GL_SAMPLES_PASSED); e("end without begin");
    glGetQueryObjectiv(q[0], GL_QUERY_RESULT, &v); e("result of never-begun");
    glGetQueryObjectiv(99, GL_QUERY_RESULT, &v); e("result of unknown id");
    glBeginQuery(GL_SAMPLES_PASSED, 55); e("begin ungenerated 55");
    glEndQuery(GL_SAMPLES_PASSED); e("end 55");
    printf("is 55 %d\n", glIsQuery(55));
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBeginQuery(GL_SAMPLES_PASSED, q[0]); e("begin q0");
    printf("is q0 %d\n", glIsQuery(q[0]));
    v = -7; glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v); printf("current %d\n", v);
    glBeginQuery(GL_SAMPLES_PASSED, q[1]); e("begin while active");
    glGetQueryObjectiv(q[0], GL_QUERY_RESULT, &v); e("result while active");
    glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
    glBegin(GL_TRIANGLES); glVertex3f(-1, -1, 0.5f); glVertex3f(1, -1, 0.5f); glVertex3f(0, 1, 0.5f); glEnd();
    glBegin(GL_LINES); glVertex2f(-0.9f, 0.8f); glVertex2f(0.9f, 0.8f); glEnd();
    glPointSize(3); glBegin(GL_POINTS); glVertex2f(0.8f, -0.8f); glEnd();
    glEndQuery(GL_SAMPLES_PASSED); e("end q0");
    v = -7; glGetQueryObjectiv(q[0], GL_QUERY_RESULT, &v); e("result"); printf("result %d\n", v);
    v = -7; glGetQueryObjectiv(q[0], GL_QUERY_RESULT_AVAILABLE, &v); e("available after the result"); printf("available %d\n", v);
    u = 7; glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &u); printf("result u %u\n", u);
    v = -7; glGetQueryObjectiv(q[0], 0x1234, &v); e("object bad pname"); printf("v %d\n", v);
    glDisable(GL_DEPTH_TEST);
    glBeginQuery(GL_SAMPLES_PASSED, q[1]);
    GLubyte px[4*10*10] = {0}; glRasterPos2f(-0.2f, -0.2f); glDrawPixels(10, 10, GL_RGBA, GL_UNSIGNED_BYTE, px);
    GLubyte bm[32] = {0xff,0xff,0xff,0xff}; glBitmap(8, 8, 0, 0, 0, 0, bm);
    glEndQuery(GL_SAMPLES_PASSED);
    glGetQueryObjectiv(q[1], GL_QUERY_RESULT, &v); printf("pixels result %d\n", v);
    glEnable(GL_DEPTH_TEST);
    glBeginQuery(GL_SAMPLES_PASSED, q[2]);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST); glStencilFunc(GL_NEVER, 0, 0xff);
    glRectf(-1, -1, 1, 1);
    glDisable(GL_STENCIL_TEST);
    glEnable(GL_ALPHA_TEST); glAlphaFunc(GL_GREATER, 0.5f); glColor4f(1,1,1,0.2f); glRectf(-1, -1, 1, 1); glDisable(GL_ALPHA_TEST);
    glColorMask(0,0,0,0); glDepthMask(0); glColor4f(1,1,1,1); glRectf(-1, -1, 1, 1); glColorMask(1,1,1,1); glDepthMask(1);
    glEndQuery(GL_SAMPLES_PASSED);
    glGetQueryObjectiv(q[2], GL_QUERY_RESULT, &v); printf("stencil/alpha/mask result %d\n", v);
    glBegin(GL_POINTS); glBeginQuery(GL_SAMPLES_PASSED, q[1]); glEnd(); e("begin inside begin/end");
    glBegin(GL_POINTS); glGenQueries(1, q); glEnd(); e("gen inside begin/end");
    glNewList(1, GL_COMPILE); glBeginQuery(GL_SAMPLES_PASSED, q[1]); glEndQuery(GL_SAMPLES_PASSED); glEndList(); e("compile begin/end query");
    v = -7; glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v); printf("current after compile %d\n", v);
    glBeginQuery(GL_SAMPLES_PASSED, q[0]); glRectf(-1, -1, 0, 0);
    glDeleteQueries(1, &q[0]); e("delete active");
    v = -7; glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v); printf("current after delete %d\n", v);
    glEndQuery(GL_SAMPLES_PASSED); e("end after delete");
    glBeginQuery(GL_SAMPLES_PASSED, q[2]); glEndQuery(GL_SAMPLES_PASSED);
    v = -7; glGetQueryObjectiv(q[2], GL_QUERY_RESULT, &v); printf("empty query result %d\n", v);
    glDeleteQueries(-1, q); e("delete -1");
    glDeleteQueries(3, q); e("delete 3"); printf("is q1 %d\n", glIsQuery(q[1]));
    return case_finish();
}
