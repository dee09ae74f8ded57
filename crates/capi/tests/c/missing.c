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
    glLogicOp(GL_XOR);
    printf("glLogicOp: 0x%x\n", glGetError());
    printf("after: 0x%x\n", glGetError());
    /* Compiled into a list: the error is raised when the list runs (and at once under
       GL_COMPILE_AND_EXECUTE); glGetClipPlane executes at once. */
    glNewList(1, GL_COMPILE);
    glLogicOp(GL_XOR);
    glEndList();
    printf("compiled: 0x%x\n", glGetError());
    glCallList(1);
    printf("called: 0x%x\n", glGetError());
    glNewList(2, GL_COMPILE_AND_EXECUTE);
    glLogicOp(GL_XOR);
    glEndList();
    printf("compiled and executed: 0x%x\n", glGetError());
    GLdouble eq[4];
    glNewList(3, GL_COMPILE);
    glGetClipPlane(GL_CLIP_PLANE0, eq);
    glEndList();
    printf("query while compiling: 0x%x\n", glGetError());
    OSMesaDestroyContext(c);
    return 0;
}
