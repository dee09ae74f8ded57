/* clause: GL 2.1 §2.14 table 2.9 unsigned glColor4ub/us/ui: c/(2^b-1); ub round-trips exactly; mesa-behaviour.md §3 */
#include "color_conv.h"
int main(int argc, char **argv) {
    cc_begin(argc, argv);
    glColor4ub(0, 1, 127, 255); cc_show("glColor4ub(0,1,127,255)");
    glColor4ub(128, 200, 254, 3); cc_show("glColor4ub(128,200,254,3)");
    glColor3ub(17, 34, 51); cc_show("glColor3ub(17,34,51)");
    glColor4us(65535, 32768, 257, 128); cc_show("glColor4us(65535,32768,257,128)");
    glColor4us(1, 32767, 49151, 65534); cc_show("glColor4us(1,32767,49151,65534)");
    glColor4ui(4294967295u, 2147483648u, 16777216u, 1u); cc_show("glColor4ui(max,2^31,2^24,1)");
    glColor3ui(858993459u, 1717986918u, 3435973836u); cc_show("glColor3ui(0.2,0.4,0.8 of max)");
    { GLubyte v[4] = {9, 99, 199, 249}; glColor4ubv(v); cc_show("glColor4ubv(9,99,199,249)"); }
    { GLushort v[3] = {1000, 20000, 60000}; glColor3usv(v); cc_show("glColor3usv(1000,20000,60000)"); }
    return case_finish();
}
