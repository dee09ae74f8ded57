/* clause: GL 2.1 §2.12 clipping against the x = -w plane with clip w = 2 (homogeneous vertices); mesa-behaviour.md §4.1 clipping */
#include "clip.h"
int main(int argc, char **argv) {
    static const float v[3][4] = {{-5.4f, -1.6f, 0, 2}, {1.8f, -1.2f, 0, 2}, {0.6f, 1.8f, 0, 2}};
    return clip_case(argc, argv, v, 20);
}
