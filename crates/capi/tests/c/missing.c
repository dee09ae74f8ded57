/* Calls entry points fixedgl does not implement: each records GL_INVALID_OPERATION and is
 * named once on stderr (unless FIXEDGL_QUIET=1). Prints the errors seen. */
#define GL_GLEXT_PROTOTYPES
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
    /* Compiled into a list: the error is raised when the list runs (and at once under
       GL_COMPILE_AND_EXECUTE); glGetHistogramParameteriv executes at once. */
    glNewList(1, GL_COMPILE);
    glIndexMask(0xf);
    glEndList();
    printf("compiled: 0x%x\n", glGetError());
    glCallList(1);
    printf("called: 0x%x\n", glGetError());
    glNewList(2, GL_COMPILE_AND_EXECUTE);
    glIndexMask(0xf);
    glEndList();
    printf("compiled and executed: 0x%x\n", glGetError());
    GLint q[1];
    glNewList(3, GL_COMPILE);
    glGetHistogramParameteriv(0x8024 /* GL_HISTOGRAM */, 0x8026 /* GL_HISTOGRAM_WIDTH */, q);
    glEndList();
    printf("query while compiling: 0x%x\n", glGetError());
    OSMesaDestroyContext(c);
    return 0;
}
