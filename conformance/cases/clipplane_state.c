/* clause: GL 2.1 §2.12, §6.1 glClipPlane/glGetClipPlane: eye-space planes under the modelview at the call, unchanged by later matrices; GL_MAX_CLIP_PLANES; errors (GL_CLIP_PLANE8, inside glBegin); glPushAttrib(GL_TRANSFORM_BIT | GL_ENABLE_BIT); glRasterPos against a plane */
#include "case.h"
static void get(GLenum p) {
    GLdouble g[4];
    glGetClipPlane(p, g);
    printf("plane 0x%04x: %.7g %.7g %.7g %.7g\n", p, g[0], g[1], g[2], g[3]);
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    case_window_ortho();
    GLint max;
    glGetIntegerv(GL_MAX_CLIP_PLANES, &max);
    printf("GL_MAX_CLIP_PLANES %d\n", max);
    get(GL_CLIP_PLANE0);
    const GLdouble e[4] = {1, 2, 3, 4};
    glPushMatrix();
    glTranslatef(1, 2, 3);
    glScalef(2, 2, 2);
    glClipPlane(GL_CLIP_PLANE1, e);
    glRotatef(40, 0, 0, 1);
    get(GL_CLIP_PLANE1);
    glPopMatrix();
    /* Rotation with uniform scale: Mesa inverts by the matrix's flags (angle-preserving). */
    glPushMatrix();
    glTranslatef(1, 2, 3);
    glScalef(2, 2, 2);
    glRotatef(40, 0, 0, 1);
    glRotatef(33, 1, 0.5f, 0);
    glClipPlane((GL_CLIP_PLANE0 + 7), e);
    glPopMatrix();
    get((GL_CLIP_PLANE0 + 7));
    /* After glLoadMatrix (analysed from the values) and then a rotation. */
    glPushMatrix();
    glLoadMatrixf((GLfloat[16]){2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 2, 3, 1});
    glRotatef(25, 0.3f, 1, 0.2f);
    glClipPlane(GL_CLIP_PLANE0 + 6, e);
    glPopMatrix();
    get(GL_CLIP_PLANE0 + 6);
    glClipPlane(GL_CLIP_PLANE0 + 8, e);
    case_errors("glClipPlane(GL_CLIP_PLANE8)");
    glGetClipPlane(GL_CLIP_PLANE0 + 8, (GLdouble[4]){0});
    case_errors("glGetClipPlane(GL_CLIP_PLANE8)");
    glEnable(GL_CLIP_PLANE0 + 8);
    case_errors("glEnable(GL_CLIP_PLANE8)");
    glBegin(GL_POINTS);
    glClipPlane(GL_CLIP_PLANE0, e);
    glEnd();
    case_errors("glClipPlane in glBegin");
    glEnable(GL_CLIP_PLANE3);
    glPushAttrib(GL_TRANSFORM_BIT);
    glDisable(GL_CLIP_PLANE3);
    glClipPlane(GL_CLIP_PLANE1, (GLdouble[4]){5, 6, 7, 8});
    glPopAttrib();
    printf("after pop: plane3 %d\n", glIsEnabled(GL_CLIP_PLANE3));
    get(GL_CLIP_PLANE1);
    GLboolean b;
    glGetBooleanv(GL_CLIP_PLANE3, &b);
    printf("glGetBooleanv(GL_CLIP_PLANE3) %d\n", b);
    glDisable(GL_CLIP_PLANE3);
    /* Raster position against x >= 8 (exactly on the plane is valid). */
    glClipPlane(GL_CLIP_PLANE2, (GLdouble[4]){1, 0, 0, -8});
    glEnable(GL_CLIP_PLANE2);
    const float xs[3] = {7.5f, 8.0f, 8.5f};
    for (int i = 0; i < 3; i++) {
        GLboolean valid;
        glRasterPos2f(xs[i], 3);
        glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
        printf("raster pos x=%g valid %d\n", xs[i], valid);
    }
    return case_finish();
}
