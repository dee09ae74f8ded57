/* gluBuild2DMipmaps reads the pixel-store state, GL_MAX_TEXTURE_SIZE and proxy texture levels
 * before its glTexImage2D calls: it must return (0, as on Mesa) without crashing or hanging.
 * Prints each return value, then the first error after the calls on a second line. */
#include <GL/osmesa.h>
#include <GL/glu.h>
#include <stdio.h>
#include <stdlib.h>
int main(void) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 8, 0, NULL);
    static unsigned char buf[32 * 32 * 4], img[16384];
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 32, 32)) return 1;
    for (unsigned i = 0; i < sizeof img; i++) img[i] = (unsigned char)(i * 7);
    GLenum first = 0, e;
    printf("%d", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 37, 21, GL_RGBA, GL_UNSIGNED_BYTE, img));
    while ((e = glGetError())) if (!first) first = e;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1); glPixelStorei(GL_UNPACK_ROW_LENGTH, 7);
    printf(" %d", gluBuild2DMipmaps(GL_TEXTURE_2D, 3, 5, 300, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, img));
    while ((e = glGetError())) if (!first) first = e;
    printf(" %d", gluBuild1DMipmaps(GL_TEXTURE_1D, GL_LUMINANCE, 77, GL_LUMINANCE, GL_FLOAT, img));
    while ((e = glGetError())) if (!first) first = e;
    printf("\n0x%x\n", first);
    OSMesaDestroyContext(ctx);
    return 0;
}
