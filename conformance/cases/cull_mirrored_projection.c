/* clause: GL 2.1 §3.5.1 facing from the window-space signed area: a mirrored projection (glScalef(-1,1,1)) flips it; mesa-behaviour.md §4.1 face/cull */
#include "cull.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION); glScalef(-1, 1, 1); glMatrixMode(GL_MODELVIEW); glEnable(GL_CULL_FACE);
    cull_scene();
    return case_finish();
}
