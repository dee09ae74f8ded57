/* clause: GL 2.1 §2.7 table 2.9 glNormal3b/s/i conversions ((2c+1)/(2^b-1), so 0 gives 1/255 for bytes), current normal stored unnormalized; mesa-behaviour.md §3, §1.1 */
#include "case.h"
static void show(const char *what) {
    GLfloat n[3];
    glGetFloatv(GL_CURRENT_NORMAL, n);
    printf("%-28s -> %.7g %.7g %.7g\n", what, n[0], n[1], n[2]);
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    glNormal3b(0, 127, -128); show("glNormal3b(0,127,-128)");
    glNormal3b(64, -1, 1); show("glNormal3b(64,-1,1)");
    glNormal3s(0, 32767, -16384); show("glNormal3s(0,32767,-16384)");
    glNormal3i(0, 2147483647, 1073741824); show("glNormal3i(0,INT_MAX,2^30)");
    glNormal3f(3, 4, 0); show("glNormal3f(3,4,0)");
    glNormal3d(0.1, -0.2, 0.3); show("glNormal3d(0.1,-0.2,0.3)");
    { GLbyte v[3] = {10, -20, 30}; glNormal3bv(v); show("glNormal3bv(10,-20,30)"); }
    return case_finish();
}
