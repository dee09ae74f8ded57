/* clause: GL 2.1 §4.3.2 glReadPixels of depth (every type, DEPTH_SCALE/BIAS applied on read), stencil (every type, INDEX_SHIFT/OFFSET in 8 bits then MAP_STENCIL) and GL_DEPTH_STENCIL (24_8 and FLOAT_32_UNSIGNED_INT_24_8_REV) from a Z24S8 buffer; docs/mesa-findings.md "Pixel path" §5 */
#include "pixel.h"
static unsigned char buf[4096];
static void rd(const char *what, GLenum f, GLenum t, int size) {
    memset(buf, 0xab, sizeof buf);
    glReadPixels(0, 0, 16, 4, f, t, buf);
    GLenum e = glGetError();
    printf("%-40s %s fnv %08x px 0,5,37:", what, px_err_name(e), px_fnv(buf, sizeof buf));
    int idx[] = {0, 5, 37};
    for (int k = 0; k < 3; k++) { printf(" "); for (int b = 0; b < size; b++) printf("%02x", buf[idx[k] * size + b]); }
    printf("\n");
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 4);
    GLuint ds[64]; for (int i = 0; i < 64; i++) ds[i] = px_rand();
    ds[0] = 0xffffff00u | 0xff; ds[1] = 0; ds[2] = 0x80000080u;
    glWindowPos2i(0, 0); glDrawPixels(16, 4, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, ds);
    static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT, 0x140B};
    static const char *tn[] = {"UNSIGNED_BYTE", "BYTE", "UNSIGNED_SHORT", "SHORT", "UNSIGNED_INT", "INT", "FLOAT", "HALF_FLOAT"};
    static const int ts[] = {1, 1, 2, 2, 4, 4, 4, 2};
    char b[64];
    for (int t = 0; t < 8; t++) { snprintf(b, sizeof b, "DEPTH %s", tn[t]); rd(b, GL_DEPTH_COMPONENT, types[t], ts[t]); }
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f); glPixelTransferf(GL_DEPTH_BIAS, 0.3f);
    for (int t = 0; t < 8; t++) { snprintf(b, sizeof b, "DEPTH %s scale .5 bias .3", tn[t]); rd(b, GL_DEPTH_COMPONENT, types[t], ts[t]); }
    glPixelTransferf(GL_DEPTH_SCALE, -2); glPixelTransferf(GL_DEPTH_BIAS, 1.5f);
    rd("DEPTH FLOAT scale -2 bias 1.5", GL_DEPTH_COMPONENT, GL_FLOAT, 4); rd("DEPTH UNSIGNED_INT scale -2 bias 1.5", GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, 4);
    glPixelTransferf(GL_DEPTH_SCALE, 1); glPixelTransferf(GL_DEPTH_BIAS, 0);
    for (int t = 0; t < 7; t++) { snprintf(b, sizeof b, "STENCIL %s", tn[t]); rd(b, GL_STENCIL_INDEX, types[t], ts[t]); }
    glPixelTransferi(GL_INDEX_SHIFT, 3); glPixelTransferi(GL_INDEX_OFFSET, 200);
    rd("STENCIL UNSIGNED_BYTE shift 3 offset 200", GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, 1); rd("STENCIL FLOAT shift 3 offset 200", GL_STENCIL_INDEX, GL_FLOAT, 4);
    glPixelTransferi(GL_INDEX_SHIFT, -2); glPixelTransferi(GL_INDEX_OFFSET, -7);
    rd("STENCIL INT shift -2 offset -7", GL_STENCIL_INDEX, GL_INT, 4);
    glPixelTransferi(GL_INDEX_SHIFT, 0); glPixelTransferi(GL_INDEX_OFFSET, 0);
    GLuint m[8] = {1000, 3, 70000, 9, 255, 256, 0xffffffffu, 42};
    glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 8, m); glPixelTransferi(GL_MAP_STENCIL, 1);
    rd("STENCIL UNSIGNED_BYTE MAP_STENCIL", GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, 1); rd("STENCIL UNSIGNED_INT MAP_STENCIL", GL_STENCIL_INDEX, GL_UNSIGNED_INT, 4);
    rd("STENCIL FLOAT MAP_STENCIL", GL_STENCIL_INDEX, GL_FLOAT, 4);
    glPixelTransferi(GL_MAP_STENCIL, 0);
    rd("DEPTH_STENCIL 24_8", GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, 4); rd("DEPTH_STENCIL FLOAT_32_24_8_REV", GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, 8);
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f); glPixelTransferi(GL_INDEX_OFFSET, 1);
    rd("DEPTH_STENCIL 24_8 depth scale .5, offset 1", GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, 4);
    rd("DEPTH_STENCIL F32 depth scale .5, offset 1", GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, 8);
    glPixelTransferf(GL_DEPTH_SCALE, 1); glPixelTransferi(GL_INDEX_OFFSET, 0);
    /* STENCIL_INDEX with GL_BITMAP never returns on Mesa 22.3.6 (as glDrawPixels). */
    rd("DEPTH BITMAP", GL_DEPTH_COMPONENT, GL_BITMAP, 1);
    rd("DEPTH_STENCIL UNSIGNED_INT", GL_DEPTH_STENCIL, GL_UNSIGNED_INT, 4);
    return case_finish();
}
