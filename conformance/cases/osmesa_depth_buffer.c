/* clause: OSMesa API: OSMesaGetDepthBuffer returns a snapshot refreshed at glFlush/glFinish, bottom row first, Z24S8 words with stencil in bits 24..31 (0.5 with stencil 0xAB reads 0xAB800000); mesa-behaviour.md §5 */
#include "osmesa_case.h"
int main(int argc, char **argv) {
    enum { W = 8, H = 8 };
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    unsigned char *buf = calloc(W * H, 4);
    OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H);
    case_info();
    glClearDepth(0.5);
    glClearStencil(0xAB);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glFinish();
    GLint w, h, bpv;
    void *zb;
    GLboolean ok = OSMesaGetDepthBuffer(ctx, &w, &h, &bpv, &zb);
    printf("OSMesaGetDepthBuffer: %d %dx%d bytesPerValue %d first word 0x%08x\n", ok, w, h, bpv, ((unsigned *)zb)[0]);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glBegin(GL_TRIANGLES);
    glVertex3f(-1, -1, -1); glVertex3f(1, -1, 0); glVertex3f(-1, 1, 1);
    glEnd();
    OSMesaGetDepthBuffer(ctx, &w, &h, &bpv, &zb);
    printf("after draw, before glFinish: first word 0x%08x\n", ((unsigned *)zb)[0]);
    glFinish();
    OSMesaGetDepthBuffer(ctx, &w, &h, &bpv, &zb);
    for (int y = 0; y < H; y += 3) {
        printf("row %d:", y);
        for (int x = 0; x < W; x++) printf(" %08x", ((unsigned *)zb)[y * W + x]);
        printf("\n");
    }
    /* image: the low 8 depth bits of each word as grey (bottom row first, as the words) */
    unsigned char *img = malloc(W * H * 4);
    for (int i = 0; i < W * H; i++) {
        unsigned z = ((unsigned *)zb)[i] & 0xFFFFFF;
        img[4 * i] = img[4 * i + 1] = img[4 * i + 2] = (unsigned char)(z >> 16);
        img[4 * i + 3] = 255;
    }
    om_write(argc, argv, img, W, H);
    OSMesaDestroyContext(ctx);
    return 0;
}
