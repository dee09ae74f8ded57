/* clause: GL 2.1 §2.14 table 2.9 signed glColor4b/s/i use (2c+1)/(2^b-1); negative values clamp to 0 at the vertex; mesa-behaviour.md §3 */
#include "color_conv.h"
int main(int argc, char **argv) {
    cc_begin(argc, argv);
    glColor4b(64, 0, -1, 127); cc_show("glColor4b(64,0,-1,127)");
    glColor4b(-128, 1, 100, 63); cc_show("glColor4b(-128,1,100,63)");
    glColor3b(127, 32, 16); cc_show("glColor3b(127,32,16)");
    glColor4s(16384, 0, -1, 32767); cc_show("glColor4s(16384,0,-1,32767)");
    glColor4s(-32768, 100, 8191, 12345); cc_show("glColor4s(-32768,100,8191,12345)");
    glColor4i(1073741824, 0, -1, 2147483647); cc_show("glColor4i(2^30,0,-1,INT_MAX)");
    glColor4i(-2147483647 - 1, 5, 536870912, 1); cc_show("glColor4i(INT_MIN,5,2^29,1)");
    { GLbyte v[4] = {10, 20, 30, 40}; glColor4bv(v); cc_show("glColor4bv(10,20,30,40)"); }
    { GLshort v[3] = {300, 3000, 30000}; glColor3sv(v); cc_show("glColor3sv(300,3000,30000)"); }
    { GLint v[4] = {1 << 24, 1 << 28, 1 << 16, -5}; glColor4iv(v); cc_show("glColor4iv(2^24,2^28,2^16,-5)"); }
    return case_finish();
}
