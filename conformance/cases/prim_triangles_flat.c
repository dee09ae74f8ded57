/* clause: GL 2.1 §2.6.1 separate triangles, §3.5; GL 2.1 §2.14.7 flat shading, provoking vertex table 2.12; mesa-behaviour.md §4.1 */
#include "prim.h"
int main(int argc, char **argv) { return prim_case(argc, argv, GL_TRIANGLES, GL_FLAT, prim_ring, 6, 1); }
