/* clause: GL 2.1 §3.5.1 culling disabled draws both windings; mesa-behaviour.md §4.1 face/cull */
#include "cull.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    
    cull_scene();
    return case_finish();
}
