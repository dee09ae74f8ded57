/* clause: GL 2.1 §3.5.1 glCullFace(GL_FRONT_AND_BACK) culls all polygons but still draws lines and points; mesa-behaviour.md §4.1 face/cull */
#include "cull.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glEnable(GL_CULL_FACE); glCullFace(GL_FRONT_AND_BACK);
    cull_scene();
    return case_finish();
}
