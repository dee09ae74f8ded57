/* Calls entry points fixedgl does not implement: each records GL_INVALID_OPERATION and is
 * named once on stderr (unless FIXEDGL_QUIET=1). Prints the errors seen. */
#include <stdio.h>
#include <GL/osmesa.h>

int main(void)
{
    unsigned char buf[4 * 4 * 4];
    OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, NULL);
    OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 4, 4);
    glClearIndex(1.0f);
    printf("glClearIndex: 0x%x\n", glGetError());
    glClearIndex(1.0f);
    printf("glClearIndex again: 0x%x\n", glGetError());
    glIndexMask(0xff);
    printf("glIndexMask: 0x%x\n", glGetError());
    printf("after: 0x%x\n", glGetError());
    OSMesaDestroyContext(c);
    return 0;
}
