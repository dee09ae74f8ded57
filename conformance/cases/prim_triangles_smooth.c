/* clause: GL 2.1 §2.6.1 separate triangles, §3.5; GL 2.1 §2.14.7 smooth shading */
#include "prim.h"
int main(int argc, char **argv) { return prim_case(argc, argv, GL_TRIANGLES, GL_SMOOTH, prim_ring, 6, 1); }
