/* clause: GL 2.1 §2.12 clipping against the x = -w (left) plane, colours interpolated in clip space; mesa-behaviour.md §4.1 clipping */
#include "clip.h"
int main(int argc, char **argv) {
    static const float v[3][4] = {{-2.7f, -0.8f, 0, 1}, {0.9f, -0.6f, 0, 1}, {0.3f, 0.9f, 0, 1}};
    return clip_case(argc, argv, v, 20);
}
