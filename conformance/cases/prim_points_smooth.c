/* clause: GL 2.1 §3.3 points (size 2); GL 2.1 §2.14.7 smooth shading */
#include "prim.h"
int main(int argc, char **argv) { return prim_case(argc, argv, GL_POINTS, GL_SMOOTH, prim_ring, 8, 2); }
