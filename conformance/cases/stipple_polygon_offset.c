/* clause: GL 2.1 §3.5.5, §3.5.6 polygon stipple with polygon offset: stippled triangles go through the draw module, which offsets each vertex (not each fragment); depth read back as text; docs/mesa-findings.md "Polygon offset" */
#include "offset.h"
int main(int argc, char **argv) {
    case_begin_ext(argc, argv, 64, 32, 16, 0);
    case_window_ortho();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GLubyte pat[128];
    for (int i = 0; i < 128; i++) pat[i] = (i / 4) & 1 ? 0xFF : 0x00;   /* every other row */
    glPolygonStipple(pat);
    glEnable(GL_POLYGON_STIPPLE);
    glPolygonOffset(3.5f, 2);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glColor3f(1, 0, 0);
    offset_tri(2.3f, 2.4f, 27, -0.8f, 0.7f, 0.3f);
    glDisable(GL_POLYGON_STIPPLE);
    glColor3f(0, 1, 0);
    offset_tri(33.3f, 2.4f, 27, -0.8f, 0.7f, 0.3f);
    for (int y = 5; y <= 9; y++) {
        offset_print_depth(7, y);
        offset_print_depth(38, y);
    }
    return case_finish();
}
