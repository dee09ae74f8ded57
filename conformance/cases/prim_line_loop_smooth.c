/* clause: GL 2.1 §2.6.1 line loop (closing segment), §3.4; GL 2.1 §2.14.7 smooth shading */
#include "prim.h"
int main(int argc, char **argv) { return prim_case(argc, argv, GL_LINE_LOOP, GL_SMOOTH, prim_ring, 8, 1); }
