/* clause: OSMesa API: OSMesaCreateContextExt depth/stencil bits choose Z24S8, Z24X8, Z16, S8 or none; GL_DEPTH_BITS/GL_STENCIL_BITS and OSMesaGetDepthBuffer bytesPerValue; mesa-behaviour.md §5 depth/stencil format choice */
#include "osmesa_case.h"
int main(int argc, char **argv) {
    (void)argc; (void)argv;
    static const int req[6][2] = {{24, 8}, {24, 0}, {32, 0}, {16, 0}, {0, 8}, {0, 0}};
    unsigned char buf[8 * 8 * 4];
    for (int i = 0; i < 6; i++) {
        OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, req[i][0], req[i][1], 0, NULL);
        if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 8, 8)) { printf("request %d/%d failed\n", req[i][0], req[i][1]); continue; }
        if (i == 0) case_info();
        glClearDepth(0.25);
        glClearStencil(0x5A);
        glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        glFinish();
        GLint db, sb, w = -1, h = -1, bpv = -1;
        void *zb = NULL;
        glGetIntegerv(GL_DEPTH_BITS, &db);
        glGetIntegerv(GL_STENCIL_BITS, &sb);
        GLboolean ok = OSMesaGetDepthBuffer(ctx, &w, &h, &bpv, &zb);
        printf("request depth %d stencil %d: GL_DEPTH_BITS %d GL_STENCIL_BITS %d; GetDepthBuffer %d %dx%d bpv %d", req[i][0], req[i][1], db, sb, ok, w, h, bpv);
        if (ok && bpv == 4) printf(" word 0x%08x", ((unsigned *)zb)[0]);
        if (ok && bpv == 2) printf(" word 0x%04x", ((unsigned short *)zb)[0]);
        printf("\n");
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        OSMesaDestroyContext(ctx);
    }
    return 0;
}
