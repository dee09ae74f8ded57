/* clause: GL 2.1 §2.12 clipping against the z = -w (near) plane, colours interpolated in clip space; mesa-behaviour.md §4.1 clipping */
#include "clip.h"
int main(int argc, char **argv) {
    static const float v[3][4] = {{-0.9f, -0.9f, -3.0f, 1}, {0.9f, -0.7f, 0.5f, 1}, {0.0f, 0.9f, 0.2f, 1}};
    return clip_case(argc, argv, v, 20);
}
