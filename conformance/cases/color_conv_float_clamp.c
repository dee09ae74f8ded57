/* clause: GL 2.1 §2.14.6 colours clamped to [0,1] at the vertex, §4.1 write as lrintf(c·255); current colour stored unclamped; mesa-behaviour.md §1.2 lighting off, §3 float→unorm8 */
#include "color_conv.h"
int main(int argc, char **argv) {
    cc_begin(argc, argv);
    glColor4f(1.7f, -0.3f, 0.5f, 2); cc_show("glColor4f(1.7,-0.3,0.5,2)");
    glColor4f(0.5f / 255, 1.5f / 255, 2.5f / 255, 3.5f / 255); cc_show("glColor4f((k+0.5)/255)");
    glColor4f(127.5f / 255, 128.5f / 255, 253.5f / 255, 254.5f / 255); cc_show("glColor4f((k+0.5)/255) high");
    glColor4d(0.1, 0.2, 0.3, 0.4); cc_show("glColor4d(0.1,0.2,0.3,0.4)");
    glColor3f(0.00196f, 0.00197f, 0.99804f); cc_show("glColor3f near half steps");
    glColor3d(-1e30, 1e30, 0.0); cc_show("glColor3d(-1e30,1e30,0)");
    { GLfloat v[4] = {0.25f, 0.75f, 0.125f, 0.875f}; glColor4fv(v); cc_show("glColor4fv quarters"); }
    { GLdouble v[3] = {1.0 / 3, 2.0 / 3, 1.0}; glColor3dv(v); cc_show("glColor3dv thirds"); }
    for (int k = 0; k < 20; k++) {
        char what[40];
        float c = (0.5f + 12.7f * k) / 255.0f;
        snprintf(what, sizeof what, "glColor3f(%.7g)", c);
        glColor3f(c, c * 0.5f, 1 - c);
        cc_show(what);
    }
    return case_finish();
}
