/* clause: GL 2.1 §2.6.1 triangle strip; GL 2.1 §2.14.7 smooth shading */
#include "prim.h"
int main(int argc, char **argv) { return prim_case(argc, argv, GL_TRIANGLE_STRIP, GL_SMOOTH, prim_band, 8, 1); }
