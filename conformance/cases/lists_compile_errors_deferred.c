/* clause: GL 2.1 §5.4 commands compiled (GL_COMPILE) with invalid arguments raise nothing while the list is compiled: Mesa's save_* functions store the call and the error comes when the list runs; this includes commands fixedgl does not implement yet (compiled as their error); the list is not run */
#include "case.h"
#define C(name, call) do { call; case_errors(name); } while (0)
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    static GLfloat v4[4] = {1, 2, 3, 4};
    static GLubyte stipple[128];
    glNewList(1, GL_COMPILE);
    C("glEnable(bad)", glEnable(0x1234));
    C("glBlendFunc(bad)", glBlendFunc(0x1234, GL_ONE));
    C("glDepthFunc(bad)", glDepthFunc(0x1234));
    C("glShadeModel(bad)", glShadeModel(0x1234));
    C("glMatrixMode(bad)", glMatrixMode(0x1234));
    C("glLightfv(bad)", glLightfv(GL_LIGHT0, 0x1234, v4));
    C("glMaterialfv(bad)", glMaterialfv(GL_FRONT, 0x1234, v4));
    C("glPointSize(-1)", glPointSize(-1));
    C("glLineWidth(0)", glLineWidth(0));
    C("glStencilOp(bad)", glStencilOp(0x1234, GL_KEEP, GL_KEEP));
    C("glPixelTransferf(bad)", glPixelTransferf(0x1234, 1));
    C("glPixelZoom", glPixelZoom(2, 2));
    C("glLogicOp(bad)", glLogicOp(0x1234));
    C("glLogicOp", glLogicOp(GL_XOR));
    C("glFogf(bad)", glFogf(0x1234, 1));
    C("glFogi", glFogi(GL_FOG_MODE, GL_LINEAR));
    C("glPolygonOffset", glPolygonOffset(1, 1));
    C("glLineStipple", glLineStipple(1, 0xf0f0));
    C("glPolygonStipple", glPolygonStipple(stipple));
    C("glClipPlane(bad)", glClipPlane(0x1234, (const GLdouble[4]){1, 0, 0, 0}));
    C("glTexParameteri(bad)", glTexParameteri(0x1234, GL_TEXTURE_MIN_FILTER, GL_NEAREST));
    C("glTexEnvi", glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL));
    C("glTexGeni", glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR));
    C("glBindTexture", glBindTexture(GL_TEXTURE_2D, 3));
    C("glClearIndex", glClearIndex(2));
    C("glIndexMask", glIndexMask(1));
    C("glBlendColor", glBlendColor(1, 0, 0, 1));
    C("glBlendEquation(bad)", glBlendEquation(0x1234));
    C("glActiveTexture(bad)", glActiveTexture(0x1234));
    C("glMultiTexCoord2f", glMultiTexCoord2f(GL_TEXTURE0, 1, 2));
    C("glPointParameterf(bad)", glPointParameterf(0x1234, 1));
    C("glSampleCoverage", glSampleCoverage(0.5f, GL_FALSE));
    C("glBlendFuncSeparate(bad)", glBlendFuncSeparate(0x1234, GL_ONE, GL_ONE, GL_ONE));
    C("glFogCoordf", glFogCoordf(0.5f));
    glEndList();
    case_errors("glEndList");
    GLint n; glGetIntegerv(GL_LIST_INDEX, &n); printf("list index after glEndList %d, list 1 exists %d\n", n, glIsList(1));
    return case_finish();
}
