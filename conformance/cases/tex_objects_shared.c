/* clause: GL 1.5 §3.8.12/OSMesa: texture objects are shared through OSMesaCreateContextExt's sharelist: a texture made in context A is drawn in context B, glDeleteTextures in B frees it for A; unshared contexts have their own names */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    OSMesaContext b = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, case_ctx);
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    tx_upload_random_2d(4, 4, 2001); tx_filter(GL_NEAREST, GL_NEAREST);
    unsigned char *buf2 = calloc(32 * 32, 4), *buf3 = calloc(32 * 32, 4);
    OSMesaMakeCurrent(c, buf3, GL_UNSIGNED_BYTE, 32, 32);
    printf("unshared IsTexture %d\n", glIsTexture(t));
    OSMesaMakeCurrent(b, buf2, GL_UNSIGNED_BYTE, 32, 32);
    printf("shared IsTexture %d\n", glIsTexture(t));
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    glBindTexture(GL_TEXTURE_2D, t);
    glEnable(GL_TEXTURE_2D); glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    tx_quad(2, 2, 30, 30, 0.01f, 0.02f, 1.01f, 1.02f);
    glFinish();
    GLuint n; glGenTextures(1, &n); printf("name generated in B %u\n", n);
    glDeleteTextures(1, &t);
    OSMesaMakeCurrent(case_ctx, case_buf, GL_UNSIGNED_BYTE, 32, 32);
    printf("A after delete in B: IsTexture %d\n", glIsTexture(t));
    /* copy B's image into A's buffer for the comparison */
    memcpy(case_buf, buf2, 32 * 32 * 4);
    OSMesaDestroyContext(b); OSMesaDestroyContext(c);
    free(buf2); free(buf3);
    if (case_out) case_write_pam(case_out, case_buf, 32, 32);
    OSMesaDestroyContext(case_ctx);
    return 0;
}
