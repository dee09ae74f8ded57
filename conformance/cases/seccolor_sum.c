/* clause: GL 2.1 §3.9 colour sum (GL 1.4 GL_COLOR_SUM with lighting off): primary + secondary colour, unclamped sum, alpha from the primary; smooth and flat (provoking vertex); GL_COLOR_SUM off ignores it; docs/mesa-findings.md "Secondary colour" */
#include "case.h"
static void tri(float x, float y) {
    glBegin(GL_TRIANGLES);
    glColor4f(0.8f, 0.1f, 0.3f, 0.6f); glSecondaryColor3f(0.7f, 0.2f, 0.0f); glVertex2f(x + 0.3f, y + 0.2f);
    glColor4f(0.1f, 0.6f, 0.2f, 0.9f); glSecondaryColor3f(0.0f, 0.5f, 0.9f); glVertex2f(x + 30.6f, y + 1.1f);
    glColor4f(0.3f, 0.2f, 0.9f, 0.3f); glSecondaryColor3ub(200, 10, 90); glVertex2f(x + 12.2f, y + 30.4f);
    glEnd();
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glClear(GL_COLOR_BUFFER_BIT);
    tri(0, 0);                         /* GL_COLOR_SUM off */
    glEnable(GL_COLOR_SUM);
    tri(32, 0);
    glShadeModel(GL_FLAT);
    tri(0, 32);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    tri(32, 32);
    glDisable(GL_BLEND);
    GLfloat c[4];
    glSecondaryColor3s(-16384, 32767, 100);
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, c);
    case_print4f("GL_CURRENT_SECONDARY_COLOR", c);
    glSecondaryColor3d(1.5, -0.25, 0.5);
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, c);
    case_print4f("GL_CURRENT_SECONDARY_COLOR", c);
    printf("GL_COLOR_SUM %d\n", glIsEnabled(GL_COLOR_SUM));
    return case_finish();
}
