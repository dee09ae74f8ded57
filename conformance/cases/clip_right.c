/* clause: GL 2.1 §2.12 clipping against the x = +w (right) plane, colours interpolated in clip space; mesa-behaviour.md §4.1 clipping */
#include "clip.h"
int main(int argc, char **argv) {
    static const float v[3][4] = {{-0.8f, -0.7f, 0, 1}, {3.1f, 0.1f, 0, 1}, {-0.5f, 0.85f, 0, 1}};
    return clip_case(argc, argv, v, 30);
}
