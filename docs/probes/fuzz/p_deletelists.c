/* glDeleteLists with huge ranges, and glEndList inside glBegin/glEnd while compiling.
 * cc -I fuzz docs/probes/fuzz/p_deletelists.c -lOSMesa -lm; run with `time` on Mesa and fixedgl. */
#include "harness.h"
#include <time.h>
static double now(void) { struct timespec t; clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t); return t.tv_sec + t.tv_nsec * 1e-9; }
int main(void)
{
    fz_out = stdout;
    fz_setup();
    GLint li = -1;
    glNewList(1, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glEndList();
    printf("glEndList inside glBegin while compiling: 0x%x\n", glGetError());
    glGetIntegerv(GL_LIST_INDEX, &li);
    printf("GL_LIST_INDEX after it: %d (0x%x)\n", li, glGetError());
    glEnd();
    glGetError();
    double t = now();
    glDeleteLists(0xFFFFFFF0u, INT_MAX);
    printf("glDeleteLists(0xFFFFFFF0, INT_MAX): 0x%x, %.2f s CPU\n", glGetError(), now() - t);
    t = now();
    glDeleteLists(1, 1 << 20);
    printf("glDeleteLists(1, 2^20): 0x%x, %.2f s CPU\n", glGetError(), now() - t);
    t = now();
    glDeleteLists(1, INT_MAX);
    printf("glDeleteLists(1, INT_MAX): 0x%x, %.2f s CPU\n", glGetError(), now() - t);
    return 0;
}
