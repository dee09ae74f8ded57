/* clause: GL 2.1 §3.6.4 glDrawPixels(GL_DEPTH_COMPONENT) with every type: the stored depth Mesa gets from each type's texture (ushort/uint/float/others), the fragments keep the raster colour and pass the depth test with their own depth; docs/mesa-findings.md "Pixel path" §3 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    px_ortho(); px_clear();
    static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT, 0x140B};
    static const char *names[] = {"UNSIGNED_BYTE", "BYTE", "UNSIGNED_SHORT", "SHORT", "UNSIGNED_INT", "INT", "FLOAT", "HALF_FLOAT"};
    glEnable(GL_DEPTH_TEST); glDepthFunc(GL_ALWAYS);
    glColor4f(0.2f, 0.6f, 0.4f, 1);
    for (int t = 0; t < 8; t++) {
        unsigned char buf[6 * 4 * 4];
        px_fill(buf, sizeof buf);
        if (types[t] == GL_FLOAT) { float *f = (float *)buf; for (int i = 0; i < 24; i++) f[i] = px_frand(-0.25f, 1.25f); }
        if (types[t] == 0x140B) { unsigned short *h = (unsigned short *)buf; for (int i = 0; i < 24; i++) h[i] = (unsigned short)(0x3000 + (px_rand() % 0x0e00)); }
        glWindowPos2i(2 + t * 7, 2);
        glDrawPixels(6, 4, GL_DEPTH_COMPONENT, types[t], buf);
        printf("%s", names[t]); px_err("");
        int sz = types[t] == GL_UNSIGNED_BYTE || types[t] == GL_BYTE ? 1 : types[t] == GL_UNSIGNED_SHORT || types[t] == GL_SHORT || types[t] == 0x140B ? 2 : 4;
        for (int k = 0; k < 6; k++) {
            int c = k, r = k % 4;
            printf("  bytes");
            for (int b = 0; b < sz; b++) printf(" %02x", buf[(r * 6 + c) * sz + b]);
            printf(" -> %06x\n", px_depth(2 + t * 7 + c, 2 + r));
        }
    }
    px_print_rgba("colour of a depth draw", 3, 3);
    /* The depth test uses the image's depths. */
    glClear(GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1); glDepthFunc(GL_ALWAYS); glRecti(2, 12, 62, 30); /* window depth 0.5 */
    GLfloat ramp[60]; for (int i = 0; i < 60; i++) ramp[i] = i / 59.0f;
    glDepthFunc(GL_LESS); glColor3f(1, 0, 0);
    for (int r = 0; r < 4; r++) { glWindowPos2i(2, 14 + r); glDrawPixels(60, 1, GL_DEPTH_COMPONENT, GL_FLOAT, ramp); }
    glDisable(GL_DEPTH_TEST);
    px_dump("ramp 0..1 against 0.5 (LESS)", 0, 14, 64, 1, 0xffffffff);
    px_hash("depth", GL_DEPTH_COMPONENT, 0, 0, 64, 32);
    return case_finish();
}
