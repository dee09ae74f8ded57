/* clause: GL 2.1 §3.3, §6.2 glPointParameter{f,i}[v]: defaults, ranges, errors (negative min/max/fade, unknown pname, inside glBegin), the scalar form of GL_POINT_DISTANCE_ATTENUATION, integer forms, glPushAttrib(GL_POINT_BIT); min/max clamp glPointSize without attenuation; the fade threshold changes nothing; docs/mesa-findings.md "Point parameters" */
#include "case.h"
static void show(const char *what) {
    GLfloat v[6];
    glGetFloatv(GL_POINT_SIZE_MIN, &v[0]);
    glGetFloatv(GL_POINT_SIZE_MAX, &v[1]);
    glGetFloatv(GL_POINT_FADE_THRESHOLD_SIZE, &v[2]);
    glGetFloatv(GL_POINT_DISTANCE_ATTENUATION, &v[3]);
    printf("%s: min %g max %g fade %g att %g %g %g\n", what, v[0], v[1], v[2], v[3], v[4], v[5]);
    case_errors(what);
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 16);
    case_window_ortho();
    glClear(GL_COLOR_BUFFER_BIT);
    show("defaults");
    GLfloat r[2];
    glGetFloatv(GL_POINT_SIZE_RANGE, r);
    printf("GL_POINT_SIZE_RANGE %g %g\n", r[0], r[1]);
    glGetFloatv(GL_ALIASED_POINT_SIZE_RANGE, r);
    printf("GL_ALIASED_POINT_SIZE_RANGE %g %g\n", r[0], r[1]);
    glGetFloatv(GL_POINT_SIZE_GRANULARITY, r);
    printf("GL_POINT_SIZE_GRANULARITY %g\n", r[0]);
    glPointParameterf(GL_POINT_SIZE_MIN, -1);
    show("min -1");
    glPointParameterf(GL_POINT_SIZE_MAX, -0.5f);
    show("max -0.5");
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, -2);
    show("fade -2");
    glPointParameterf(GL_POINT_SIZE_MAX, 0);
    show("max 0");
    glPointParameterf(GL_POINT_SIZE, 1);
    show("GL_POINT_SIZE as pname");
    glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 2);
    show("scalar attenuation");
    glPointParameteri(GL_POINT_SIZE_MIN, 3);
    glPointParameteri(GL_POINT_SIZE_MAX, 9);
    GLint iv[3] = {1, 0, 0};
    glPointParameteriv(GL_POINT_DISTANCE_ATTENUATION, iv);
    glPointParameteriv(GL_POINT_FADE_THRESHOLD_SIZE, (GLint[1]){4});
    show("integer forms");
    glBegin(GL_POINTS);
    glPointParameterf(GL_POINT_SIZE_MIN, 1);
    glEnd();
    show("in glBegin");
    glPushAttrib(GL_POINT_BIT);
    glPointParameterf(GL_POINT_SIZE_MIN, 0.5f);
    glPointParameterf(GL_POINT_SIZE_MAX, 100);
    glPopAttrib();
    show("after glPopAttrib");
    /* min 3, max 9 clamp glPointSize without attenuation. */
    static const float sz[6] = {1, 2.5f, 4, 8.6f, 12, 30};
    glColor3f(1, 1, 0);
    for (int i = 0; i < 6; i++) {
        glPointSize(sz[i]);
        glBegin(GL_POINTS);
        glVertex2f(5.5f + 10 * i, 7.5f);
        glEnd();
    }
    return case_finish();
}
