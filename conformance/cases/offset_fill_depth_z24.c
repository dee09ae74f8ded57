/* clause: GL 2.1 §3.5.5 polygon offset (GL_POLYGON_OFFSET_FILL): factor·max slope + units·r on filled triangles in llvmpipe's set-up, 24-bit depth; depth read back as text */
#include "offset.h"
static const float params[6][2] = {{0, 1}, {0, 4}, {1, 0}, {2.5f, 1}, {-1, -3}, {0.5f, 100000}};
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_POLYGON_OFFSET_FILL);
    for (int i = 0; i < 6; i++) {
        glPolygonOffset(params[i][0], params[i][1]);
        float x0 = 2.3f + (i % 3) * 21, y0 = 2.6f + (i / 3) * 30;
        glColor3f(0.2f + 0.13f * i, 0.5f, 1 - 0.1f * i);
        offset_tri(x0, y0, 19, -0.3f + 0.1f * i, 0.4f, -0.2f * i);
        offset_print_depth((int)x0 + 4, (int)y0 + 4);
        offset_print_depth((int)x0 + 9, (int)y0 + 6);
        offset_print_depth((int)x0 + 3, (int)y0 + 12);
    }
    GLfloat f, u;
    glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &f);
    glGetFloatv(GL_POLYGON_OFFSET_UNITS, &u);
    printf("factor %g units %g fill %d line %d point %d\n", f, u, glIsEnabled(GL_POLYGON_OFFSET_FILL),
           glIsEnabled(GL_POLYGON_OFFSET_LINE), glIsEnabled(GL_POLYGON_OFFSET_POINT));
    return case_finish();
}
