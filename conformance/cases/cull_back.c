/* clause: GL 2.1 §3.5.1 glCullFace(GL_BACK) removes the clockwise triangle; mesa-behaviour.md §4.1 face/cull */
#include "cull.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glEnable(GL_CULL_FACE);
    cull_scene();
    return case_finish();
}
