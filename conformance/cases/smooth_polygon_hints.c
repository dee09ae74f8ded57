/* clause: GL 2.1 §3.5.6, §5.6 GL_POLYGON_SMOOTH and the smoothing hints: no effect on llvmpipe (docs/mesa-findings.md "Antialiasing"); the enable and hints are stored and queryable; glHint errors */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 48, 48);
    case_window_ortho();
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_POLYGON_SMOOTH);
    glHint(GL_POLYGON_SMOOTH_HINT, GL_NICEST);
    glHint(GL_LINE_SMOOTH_HINT, GL_FASTEST);
    glHint(GL_POINT_SMOOTH_HINT, GL_NICEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE);
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0, 0, 0.8f); glVertex2f(2.3f, 3.4f);
    glColor4f(0, 1, 0, 0.8f); glVertex2f(45.7f, 8.2f);
    glColor4f(0, 0, 1, 0.8f); glVertex2f(17.1f, 44.6f);
    glEnd();
    GLint h[3];
    glGetIntegerv(GL_POLYGON_SMOOTH_HINT, &h[0]);
    glGetIntegerv(GL_LINE_SMOOTH_HINT, &h[1]);
    glGetIntegerv(GL_POINT_SMOOTH_HINT, &h[2]);
    printf("hints 0x%04x 0x%04x 0x%04x smooth %d\n", h[0], h[1], h[2], glIsEnabled(GL_POLYGON_SMOOTH));
    glHint(GL_POLYGON_SMOOTH_HINT, GL_ONE);
    case_errors("glHint(GL_ONE)");
    return case_finish();
}
