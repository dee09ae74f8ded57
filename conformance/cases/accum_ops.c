/* clause: GL 2.1 §4.2.4 glAccum ACCUM/MULT/ADD sequences in Mesa's f32 with C truncation and int16 wrap-around (no saturation): random images and values, results read with RETURN; ADD 0 and MULT 1 are no-ops; docs/mesa-findings.md "Pixel path" §8 */
#include "pixel.h"
#define W 24
#define H 16
static unsigned char img[W * H * 4];
int main(int argc, char **argv) {
    px_begin_accum(argc, argv, W, H, 16);
    px_ortho(); px_clear();
    glClearAccum(0, 0, 0, 0); glClear(GL_ACCUM_BUFFER_BIT);
    for (int s = 0; s < 12; s++) {
        px_fill(img, sizeof img);
        glWindowPos2i(0, 0); glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, img);
        GLenum ops[] = {GL_ACCUM, GL_MULT, GL_ADD, GL_ACCUM, GL_LOAD};
        GLenum op = ops[px_rand() % 5];
        float v = px_frand(-1.5f, 1.5f);
        if (s == 3) { op = GL_ADD; v = 0; }
        if (s == 4) { op = GL_MULT; v = 1; }
        glAccum(op, v);
        glAccum(GL_RETURN, 1);
        printf("step %d: %s %.9g", s, op == GL_ACCUM ? "ACCUM" : op == GL_MULT ? "MULT" : op == GL_ADD ? "ADD" : "LOAD", v);
        px_hash("", GL_RGBA, 0, 0, W, H);
        glAccum(GL_RETURN, -1); px_hash("  RETURN -1", GL_RGBA, 0, 0, W, H);
    }
    /* wrap-around: ADD 0.6 twice goes past 32767 */
    glClearAccum(0.5f, 0.5f, 0.5f, 0.5f); glClear(GL_ACCUM_BUFFER_BIT);
    glAccum(GL_ADD, 0.6f); glAccum(GL_RETURN, 1); px_print_rgba("0.5 + 0.6 (wraps)", 1, 1);
    glClear(GL_ACCUM_BUFFER_BIT); glAccum(GL_MULT, -3); glAccum(GL_RETURN, -1); px_print_rgba("0.5 * -3, RETURN -1", 1, 1);
    glClear(GL_ACCUM_BUFFER_BIT); glAccum(GL_ADD, -1); glAccum(GL_ADD, -1); glAccum(GL_RETURN, 1); px_print_rgba("0.5 - 1 - 1 (wraps)", 1, 1);
    glReadBuffer(GL_NONE); glAccum(GL_LOAD, 1); px_err("LOAD with READ_BUFFER NONE"); glReadBuffer(GL_FRONT);
    glAccum(GL_RETURN, 1); px_print_rgba("  unchanged accumulation", 1, 1);
    return case_finish();
}
