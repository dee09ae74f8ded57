/* clause: GL 2.1 §2.8 glDrawElements of every primitive mode, flat shading (§2.14.7 provoking vertex); mesa-behaviour.md §4.1 quad split by path */
#include "arrays_modes.h"
int main(int argc, char **argv) { return am_case(argc, argv, GL_FLAT, 1); }
