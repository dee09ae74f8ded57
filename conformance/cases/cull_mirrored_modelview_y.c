/* clause: GL 2.1 §3.5.1 facing after a y-mirrored modelview and GL_CW front face (the flips cancel); mesa-behaviour.md §4.1 face/cull */
#include "cull.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glScalef(1, -1, 1); glFrontFace(GL_CW); glEnable(GL_CULL_FACE);
    cull_scene();
    return case_finish();
}
