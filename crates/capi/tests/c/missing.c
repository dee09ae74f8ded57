/* Calls entry points fixedgl does not implement: each records GL_INVALID_OPERATION and is
 * named once on stderr (unless FIXEDGL_QUIET=1). Prints the errors seen. */
#include <stdio.h>
#include <GL/osmesa.h>

int main(void)
{
    unsigned char buf[4 * 4 * 4];
    OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, NULL);
    OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 4, 4);
    glAccum(GL_ACCUM, 1.0f);
    printf("glAccum: 0x%x\n", glGetError());
    glAccum(GL_ACCUM, 1.0f);
    printf("glAccum again: 0x%x\n", glGetError());
    GLint r = glRenderMode(GL_SELECT);
    printf("glRenderMode: %d 0x%x\n", r, glGetError());
    printf("after: 0x%x\n", glGetError());
    OSMesaDestroyContext(c);
    return 0;
}
