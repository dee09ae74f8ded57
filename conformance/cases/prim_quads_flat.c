/* clause: GL 2.1 §2.6.1 separate quadrilaterals; GL 2.1 §2.14.7 flat shading, provoking vertex table 2.12; mesa-behaviour.md §4.1; mesa-behaviour.md §4.1 quad split */
#include "prim.h"
int main(int argc, char **argv) { return prim_case(argc, argv, GL_QUADS, GL_FLAT, prim_quads, 8, 1); }
