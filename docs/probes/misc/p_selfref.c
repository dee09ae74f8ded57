/* A display list that calls itself: how deep Mesa's expansion goes (GL_MAX_LIST_NESTING), and
 * the cost of a list that calls itself twice (2^k expansion). */
#include "pr.h"
#include <time.h>
static double now(void) { struct timespec t; clock_gettime(CLOCK_MONOTONIC, &t); return t.tv_sec + t.tv_nsec * 1e-9; }
int main(int argc, char **argv) {
    ctx_open(8, 8);
    GLint nest; glGetIntegerv(GL_MAX_LIST_NESTING, &nest); printf("GL_MAX_LIST_NESTING %d\n", nest);
    /* list 1: translate by 1 then call itself once: the modelview after glCallList(1) counts the expansions */
    glNewList(1, GL_COMPILE); glTranslatef(1, 0, 0); glCallList(1); glEndList();
    glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glCallList(1);
    GLfloat m[16]; glGetFloatv(GL_MODELVIEW_MATRIX, m); printf("self-call once: translations executed %g\n", m[12]);
    err("after");
    /* the same through glCallLists */
    GLuint one = 2;
    glNewList(2, GL_COMPILE); glTranslatef(1, 0, 0); glCallLists(1, GL_UNSIGNED_INT, &one); glEndList();
    glLoadIdentity(); glCallList(2);
    glGetFloatv(GL_MODELVIEW_MATRIX, m); printf("self-call once via glCallLists: translations executed %g\n", m[12]);
    /* list 3 calls list 4 which calls list 3 */
    glNewList(3, GL_COMPILE); glTranslatef(1, 0, 0); glCallList(4); glEndList();
    glNewList(4, GL_COMPILE); glTranslatef(0, 1, 0); glCallList(3); glEndList();
    glLoadIdentity(); glCallList(3);
    glGetFloatv(GL_MODELVIEW_MATRIX, m); printf("3<->4: x %g y %g\n", m[12], m[13]);
    /* twice: 2^(depth) expansions; time the first few depths by bounding through a chain */
    int k = argc > 1 ? atoi(argv[1]) : 16;
    for (int d = 1; d <= k; d++) {
        /* list 100+d calls list 100+d-1 twice; list 100 translates */
        glNewList(100 + d, GL_COMPILE);
        if (d == 1) { glTranslatef(1, 0, 0); glTranslatef(1, 0, 0); } else { glCallList(100 + d - 1); glCallList(100 + d - 1); }
        glEndList();
    }
    glLoadIdentity(); double t0 = now(); glCallList(100 + k); double t1 = now();
    glGetFloatv(GL_MODELVIEW_MATRIX, m); printf("binary chain of %d: translations %g\n", k, m[12]);
    fprintf(stderr, "time %.3f s\n", t1 - t0);
    /* deepest nesting reached by a chain: list 200+d calls 200+d-1, list 200 translates */
    for (int d = 0; d <= 80; d++) {
        glNewList(200 + d, GL_COMPILE);
        if (d == 0) glTranslatef(1, 0, 0); else { glTranslatef(0, 1, 0); glCallList(200 + d - 1); }
        glEndList();
    }
    for (int d = 62; d <= 66; d++) {
        glLoadIdentity(); glCallList(200 + d);
        glGetFloatv(GL_MODELVIEW_MATRIX, m); printf("chain of depth %d: x %g y %g\n", d, m[12], m[13]);
    }
    /* a list calling itself twice (binary self-recursion, 2^64 calls): bounded? */
    if (argc > 2) {
        glNewList(5, GL_COMPILE); glTranslatef(1, 0, 0); glCallList(5); glCallList(5); glEndList();
        glLoadIdentity(); t0 = now(); glCallList(5); t1 = now();
        glGetFloatv(GL_MODELVIEW_MATRIX, m); printf("binary self-recursion: %g\n", m[12]);
        fprintf(stderr, "time %.3f s\n", t1 - t0);
    }
    err("end");
    return 0;
}
