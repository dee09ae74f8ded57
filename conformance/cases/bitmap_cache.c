/* clause: GL 2.1 §3.7 with llvmpipe's bitmap cache: batched bitmaps are drawn with the state of the last glBitmap call, a colour or depth change or a bitmap outside the batch flushes it, z within 1e-6 is shared, draws/clears/glFinish flush with the earlier state; docs/mesa-findings.md "Pixel path" §2 (st_cb_bitmap.c) */
#include "pixel.h"
static const GLubyte one[1] = {0x80};
static void blue(void) { glClearColor(0, 0, 1, 1); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT); glClearColor(0, 0, 0, 0); }
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    px_ortho();
    blue();
    glColor4f(1, 0, 0, 0.5f); glWindowPos2i(10, 10); glBitmap(1, 1, 0, 0, 0, 0, one);
    glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glWindowPos2i(12, 10); glBitmap(1, 1, 0, 0, 0, 0, one); glDisable(GL_BLEND); glFinish();
    printf("a. blend enabled between two batched bitmaps: %08x %08x\n", px_u32(10, 10), px_u32(12, 10));
    blue(); glWindowPos2i(10, 10); glBitmap(1, 1, 0, 0, 0, 0, one); glEnable(GL_BLEND); glFinish(); glDisable(GL_BLEND);
    printf("b. blend enabled then glFinish: %08x\n", px_u32(10, 10));
    blue(); glWindowPos2i(10, 10); glBitmap(1, 1, 0, 0, 0, 0, one); glEnable(GL_BLEND); glColor4f(0, 1, 0, 0.5f);
    glWindowPos2i(12, 10); glBitmap(1, 1, 0, 0, 0, 0, one); glDisable(GL_BLEND); glFinish();
    printf("c. colour change flushes with the new state: %08x %08x\n", px_u32(10, 10), px_u32(12, 10));
    blue(); glColor4f(1, 0, 0, 0.5f); glWindowPos2i(10, 10); glBitmap(1, 1, 0, 0, 0, 0, one); glEnable(GL_BLEND);
    glWindowPos2i(10, 50); glBitmap(1, 1, 0, 0, 0, 0, one); glDisable(GL_BLEND); glFinish();
    printf("d. bitmap outside the batch: %08x %08x\n", px_u32(10, 10), px_u32(10, 50));
    blue(); glWindowPos2i(10, 10); glBitmap(1, 1, 0, 0, 0, 0, one); glEnable(GL_BLEND);
    glBegin(GL_POINTS); glVertex2f(30.5f, 30.5f); glEnd(); glDisable(GL_BLEND); glFinish();
    printf("e. a draw flushes first: %08x %08x\n", px_u32(10, 10), px_u32(30, 30));
    blue(); glEnable(GL_DEPTH_TEST); glDepthFunc(GL_ALWAYS);
    glWindowPos3f(10, 10, 0.5f); glBitmap(1, 1, 0, 0, 0, 0, one);
    glWindowPos3f(12, 10, 0.5000009f); glBitmap(1, 1, 0, 0, 0, 0, one);
    glWindowPos3f(14, 10, 0.500002f); glBitmap(1, 1, 0, 0, 0, 0, one); glFinish();
    printf("f. depths %06x %06x %06x\n", px_depth(10, 10), px_depth(12, 10), px_depth(14, 10));
    glClear(GL_COLOR_BUFFER_BIT); glColor3f(0, 0, 1);
    { static GLubyte f[64]; memset(f, 0xff, 64); glWindowPos3f(0, 0, 0.5f); glBitmap(32, 16, 0, 0, 0, 0, f); } glFinish();
    glColor3f(1, 0, 0); glDepthFunc(GL_LESS); glWindowPos3f(10, 10, 0.7f); glBitmap(1, 1, 0, 0, 0, 0, one);
    glDepthFunc(GL_GREATER); glWindowPos3f(12, 10, 0.7f); glBitmap(1, 1, 0, 0, 0, 0, one); glFinish();
    printf("g. depth func changed between batched bitmaps: %08x %08x\n", px_u32(10, 10), px_u32(12, 10));
    glDisable(GL_DEPTH_TEST); glDepthFunc(GL_LESS);
    blue(); glColor4f(1, 1, 0, 0.5f); glEnable(GL_BLEND);
    glWindowPos2i(20, 20); glBitmap(8, 1, 0, 0, 0, 0, (const GLubyte *)"\xff");
    glWindowPos2i(24, 20); glBitmap(8, 1, 0, 0, 0, 0, (const GLubyte *)"\xff"); glFinish(); glDisable(GL_BLEND);
    printf("h. overlapping batched bitmaps blend once: %08x %08x %08x\n", px_u32(21, 20), px_u32(26, 20), px_u32(30, 20));
    blue(); glWindowPos2i(20, 30); glBitmap(1, 1, 0, 0, 0, 0, one); glEnable(GL_BLEND); glEnable(GL_SCISSOR_TEST); glScissor(0, 0, 64, 64);
    glWindowPos2i(22, 30); glBitmap(1, 1, 0, 0, 0, 0, one); glDisable(GL_SCISSOR_TEST); glDisable(GL_BLEND); glFinish();
    printf("i. enabling the scissor flushes: %08x %08x\n", px_u32(20, 30), px_u32(22, 30));
    return case_finish();
}
