/* clause: GL 2.1 §2.6.1 triangle strip; GL 2.1 §2.14.7 flat shading, provoking vertex table 2.12; mesa-behaviour.md §4.1 */
#include "prim.h"
int main(int argc, char **argv) { return prim_case(argc, argv, GL_TRIANGLE_STRIP, GL_FLAT, prim_band, 8, 1); }
