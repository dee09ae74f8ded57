/* clause: GL 2.1 §2.14 + §2.14.6 lighting off: the current colour is used, clamped to [0,1]: glColor4f(1.7,-0.3,0.5,2) gives (255,0,128,255); mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glDisable(GL_LIGHTING);
    static const float c[16][4] = {
        {1.7f, -0.3f, 0.5f, 2.0f}, {-1, -1, -1, -1}, {2, 2, 2, 2}, {0.25f, 0.5f, 0.75f, 1},
        {1.0001f, 0.0f, -0.0001f, 0.5f}, {0.6f, 1e6f, -1e6f, 0.3f}, {0.2f, 0.4f, 0.6f, 0.8f}, {3, 0.1f, 0.1f, 1},
        {0.1f, 3, 0.1f, 1}, {0.1f, 0.1f, 3, 1}, {-0.5f, 0.5f, 1.5f, 1}, {0.5f, 0.5f, 0.5f, -2},
        {0.9f, 0.1f, 0.4f, 1}, {0.3f, 0.9f, 0.2f, 1}, {0.7f, 0.7f, 0.1f, 1}, {0.1f, 0.6f, 0.9f, 1}};
    for (int i = 0; i < 16; i++) {
        glColor4fv(c[i]);
        lc_cell(i % 4, i / 4, 0, 0, -3, 1, 0);
    }
    GLfloat cur[4];
    glColor4f(1.7f, -0.3f, 0.5f, 2.0f);
    glGetFloatv(GL_CURRENT_COLOR, cur);
    lc_print("current colour (stored unclamped)", cur, 4);
    return case_finish();
}
