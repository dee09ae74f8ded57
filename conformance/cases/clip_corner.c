/* clause: GL 2.1 §2.12 clipping against two planes at once (x = +w and y = +w), colours interpolated in clip space; mesa-behaviour.md §4.1 clipping */
#include "clip.h"
int main(int argc, char **argv) {
    static const float v[3][4] = {{-0.9f, -0.9f, 0, 1}, {2.4f, 0.3f, 0, 1}, {0.2f, 2.2f, 0, 1}};
    return clip_case(argc, argv, v, 50);
}
