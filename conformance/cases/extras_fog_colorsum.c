/* clause: GL 2.1 §3.9, §3.10 colour sum before fog with lighting off: (primary + secondary) unclamped, then fog blends it with the fog colour, then the clamp; linear and exp fog; docs/mesa-findings.md "colour sum, lighting off" */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    case_window_ortho();
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_COLOR_SUM);
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, (GLfloat[4]){0.1f, 0.2f, 0.9f, 1});
    for (int m = 0; m < 2; m++) {
        glFogi(GL_FOG_MODE, m ? GL_EXP : GL_LINEAR);
        glFogf(GL_FOG_START, -0.5f);
        glFogf(GL_FOG_END, 1.2f);
        glFogf(GL_FOG_DENSITY, 1.3f);
        float x = 32.0f * m;
        glBegin(GL_TRIANGLES);
        glColor4f(0.8f, 0.3f, 0.1f, 0.7f); glSecondaryColor3f(0.8f, 0.5f, 0.2f); glVertex3f(x + 0.4f, 0.3f, 0.9f);
        glColor4f(0.2f, 0.7f, 0.4f, 0.7f); glSecondaryColor3f(0.1f, 0.6f, 0.9f); glVertex3f(x + 31.6f, 2.2f, -0.8f);
        glColor4f(0.5f, 0.5f, 0.9f, 0.7f); glSecondaryColor3f(0.7f, 0.0f, 0.4f); glVertex3f(x + 12.3f, 31.7f, 0.1f);
        glEnd();
        case_print_pixel((int)x + 10, 8);
        case_print_pixel((int)x + 20, 5);
    }
    return case_finish();
}
