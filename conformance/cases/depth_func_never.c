/* clause: GL 2.1 §4.1.6 depth buffer test, glDepthFunc(GL_NEVER); mesa-behaviour.md §3 depth (llvmpipe rounds z·(2^24-1)) */
#include "depth.h"
int main(int argc, char **argv) { return depth_case(argc, argv, GL_NEVER); }
