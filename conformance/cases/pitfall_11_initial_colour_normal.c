/* clause: peers.md §4 pitfall 11 (wrong initial current colour and normal); GL 2.1 table 6.5: current colour (1,1,1,1), normal (0,0,1): left unlit white with alpha 1, right lit with the default normal; mesa-behaviour.md §2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    lc_grid(2, 1, 32);
    GLfloat v[4];
    glGetFloatv(GL_CURRENT_COLOR, v);
    lc_print("current colour", v, 4);
    glGetFloatv(GL_CURRENT_NORMAL, v);
    lc_print("current normal", v, 3);
    lc_cell(0, 0, 0, 0, -3, 1, 0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_light4(GL_LIGHT0, GL_POSITION, 0.6f, 0, 0.8f, 0); /* n·L = 0.8 with n = (0,0,1); (1,0,0) would give 0.6 */
    lc_cell(1, 0, 0, 0, -3, 1, 0);
    return case_finish();
}
