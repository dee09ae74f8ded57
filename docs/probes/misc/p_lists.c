/* Display-list edge cases of issue 26: glEndList inside glBegin/glEnd, a list ending inside a
 * primitive, glCallList(0), glNewList error precedence, glGenLists/glDeleteLists names and huge
 * ranges, glCallList inside glBegin of a list holding complete Begin/End pairs, glRect in a list
 * inside Begin/End. */
#include "pr.h"
#include <time.h>
static double now(void) { struct timespec t; clock_gettime(CLOCK_MONOTONIC, &t); return t.tv_sec + t.tv_nsec * 1e-9; }
static void tri(float x0, float y0) { glVertex2f(x0, y0); glVertex2f(x0 + 4, y0); glVertex2f(x0, y0 + 4); }
static void state(const char *tag) {
    GLint li, lm; glGetIntegerv(GL_LIST_INDEX, &li); glGetIntegerv(GL_LIST_MODE, &lm);
    printf("  %s: list index %d mode 0x%x\n", tag, li, lm);
}
int main(void) {
    ctx_open(16, 16);
    ortho();
    glColor3f(1, 1, 1);
    /* 1. glEndList between glBegin and glEnd of a GL_COMPILE_AND_EXECUTE list */
    clear();
    glNewList(1, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_TRIANGLES); tri(1, 1);
    glEndList(); err("1 glEndList inside an executed glBegin");
    state("after");
    glVertex2f(9, 1); glVertex2f(13, 1); glVertex2f(9, 5);
    glEnd(); err("1 glEnd");
    printf("  lit after the block: %d (triangle 1 at (1,1), 2 at (9,1))\n", lit());
    clear(); glCallList(1); err("1 glCallList(1)"); printf("  glCallList(1) lit %d\n", lit());
    glBegin(GL_POINTS); glEnd(); err("1 glBegin/glEnd after glCallList(1)");
    /* 2. GL_COMPILE list ending inside its primitive */
    glNewList(2, GL_COMPILE); glBegin(GL_TRIANGLES); tri(1, 1); glVertex2f(9, 1); glEndList(); err("2 glEndList inside a compiled glBegin");
    state("after");
    clear(); glCallList(2); err("2 glCallList(2)");
    GLint v; glGetIntegerv(GL_CURRENT_COLOR, &v);
    printf("  lit %d\n", lit());
    glVertex2f(13, 1); glVertex2f(9, 5); glEnd(); err("2 vertices and glEnd after glCallList(2)");
    printf("  lit %d\n", lit());
    /* 2b. the same, then glBegin right after */
    clear(); glCallList(2); glBegin(GL_TRIANGLES); tri(9, 9); glEnd(); err("2b glBegin after glCallList(2)");
    printf("  lit %d\n", lit());
    /* 2c. list holding glEnd only, called after an open glBegin */
    glNewList(3, GL_COMPILE); glVertex2f(13, 1); glVertex2f(9, 5); glEnd(); glEndList(); err("2c compile glEnd alone");
    clear(); glBegin(GL_TRIANGLES); glVertex2f(9, 1); glCallList(3); err("2c glCallList(glEnd list) inside glBegin");
    glEnd(); err("2c glEnd");
    printf("  lit %d\n", lit());
    /* 2d. attribute calls after the last vertex of a compiled block */
    glNewList(4, GL_COMPILE); glBegin(GL_TRIANGLES); tri(1, 1); glColor3f(1, 0, 0); glEnd(); glEndList(); err("2d compile");
    clear(); glColor3f(0, 1, 0); glCallList(4); err("2d call");
    GLfloat c[4]; glGetFloatv(GL_CURRENT_COLOR, c); printf("  current colour after %g %g %g, pixel %08x\n", c[0], c[1], c[2], px(1, 1));
    glBegin(GL_TRIANGLES); tri(9, 9); glEnd(); printf("  next block colour %08x\n", px(9, 9));
    glNewList(5, GL_COMPILE); glBegin(GL_TRIANGLES); tri(1, 1); glColor3f(0, 0, 1); glEndList(); err("2e compile, colour after last vertex, no glEnd");
    clear(); glColor3f(0, 1, 0); glCallList(5); err("2e call");
    glGetFloatv(GL_CURRENT_COLOR, c); printf("  current colour after %g %g %g\n", c[0], c[1], c[2]);
    glVertex2f(9, 9); glVertex2f(13, 9); glVertex2f(9, 13); glEnd(); err("2e vertices after");
    printf("  lit %d, pixel (1,1) %08x (9,9) %08x\n", lit(), px(1, 1), px(9, 9));
    glColor3f(1, 1, 1);
    /* 3. glCallList(0) */
    glCallList(0); err("3 glCallList(0)");
    glNewList(6, GL_COMPILE); glCallList(0); glEndList(); err("3 compile glCallList(0)");
    glCallList(6); err("3 call list holding glCallList(0)");
    glNewList(7, GL_COMPILE_AND_EXECUTE); glCallList(0); glEndList(); err("3 compile-and-execute glCallList(0)");
    glListBase(0); GLuint zero = 0; glCallLists(1, GL_UNSIGNED_INT, &zero); err("3 glCallLists of 0");
    /* 4. glNewList errors */
    glNewList(0, GL_COMPILE); err("4 glNewList(0, COMPILE)");
    glNewList(8, 0x1234); err("4 glNewList(8, bad)");
    glNewList(0, 0x1234); err("4 glNewList(0, bad)");
    glNewList(8, GL_COMPILE); glNewList(0, 0x1234); err("4 glNewList(0, bad) while compiling"); state("after");
    glNewList(9, GL_COMPILE); err("4 glNewList(9) while compiling"); state("after");
    glEndList(); err("4 glEndList");
    printf("  glIsList(8) %d glIsList(9) %d\n", glIsList(8), glIsList(9));
    glBegin(GL_POINTS); glNewList(0, 0x1234); glEnd(); err("4 glNewList(0, bad) inside glBegin");
    /* 5. glGenLists names */
    GLuint a = glGenLists(1); printf("5 glGenLists(1) = %u\n", a);
    glNewList(1000, GL_COMPILE); glEndList();
    a = glGenLists(1); printf("5 after list 1000: glGenLists(1) = %u\n", a);
    glDeleteLists(1000, 2);
    a = glGenLists(2); printf("5 after deleting 1000..1001: glGenLists(2) = %u\n", a);
    glNewList(5000, GL_COMPILE); printf("  while compiling 5000: glGenLists(1) = %u\n", glGenLists(1)); glEndList();
    printf("  after glEndList: glGenLists(1) = %u\n", glGenLists(1));
    printf("  glIsList(5000) %d glIsList(4999) %d\n", glIsList(5000), glIsList(4999));
    glNewList(0xFFFFFFF0u, GL_COMPILE); glEndList();
    a = glGenLists(1); printf("5 after list 0xFFFFFFF0: glGenLists(1) = %u\n", a);
    a = glGenLists(100); printf("5 then glGenLists(100) = %u\n", a); err("5");
    glGenLists(-1); err("5 glGenLists(-1)");
    /* 6. glDeleteLists ranges */
    double t0 = now();
    glDeleteLists(0xFFFFFFF0u, 0x7FFFFFFF); err("6 glDeleteLists(0xFFFFFFF0, INT_MAX)");
    double t1 = now();
    fprintf(stderr, "delete time %.3f\n", t1 - t0);
    printf("  glIsList(0xFFFFFFF0) %d\n", glIsList(0xFFFFFFF0u));
    glDeleteLists(0xFFFFFFF0u, 1); printf("  after glDeleteLists(0xFFFFFFF0, 1): %d\n", glIsList(0xFFFFFFF0u));
    glDeleteLists(1, -1); err("6 glDeleteLists(1, -1)");
    glDeleteLists(0, 3); err("6 glDeleteLists(0, 3)"); printf("  glIsList(1) %d glIsList(2) %d\n", glIsList(1), glIsList(2));
    glDeleteLists(5000, 0); printf("  glDeleteLists(5000, 0): glIsList(5000) %d\n", glIsList(5000));
    printf("  glIsList(0) %d\n", glIsList(0));
    /* 7. glCallList inside glBegin of a list holding complete Begin/End pairs */
    glNewList(20, GL_COMPILE); glColor3f(1, 0, 0); glBegin(GL_TRIANGLES); tri(1, 1); glEnd(); glTranslatef(1, 0, 0); glEndList();
    clear(); glColor3f(1, 1, 1); glLoadIdentity();
    glBegin(GL_TRIANGLES); glVertex2f(9, 9); glCallList(20); err("7 glCallList inside glBegin"); glVertex2f(13, 9); glVertex2f(9, 13); glEnd(); err("7 glEnd");
    GLfloat m[16]; glGetFloatv(GL_MODELVIEW_MATRIX, m); glGetFloatv(GL_CURRENT_COLOR, c);
    printf("  lit %d, (1,1) %08x (9,9) %08x, translate %g, colour %g %g %g\n", lit(), px(1, 1), px(9, 9), m[12], c[0], c[1], c[2]);
    glLoadIdentity();
    /* 8. glRect inside glBegin/glEnd in a compiled list */
    glColor3f(1, 1, 1);
    glNewList(21, GL_COMPILE); glBegin(GL_TRIANGLES); glVertex2f(9, 9); glVertex2f(13, 9); glRectf(1, 1, 5, 5); glVertex2f(9, 13); glEnd(); glEndList(); err("8 compile glRect inside glBegin");
    clear(); glCallList(21); err("8 call");
    printf("  lit %d, (2,2) %08x (9,9) %08x (10,10) %08x\n", lit(), px(2, 2), px(9, 9), px(10, 10));
    glBegin(GL_POINTS); glEnd(); err("8 glBegin after");
    glNewList(22, GL_COMPILE_AND_EXECUTE); glBegin(GL_TRIANGLES); glVertex2f(9, 9); glVertex2f(13, 9); glRectf(1, 1, 5, 5); glVertex2f(9, 13); glEnd(); glEndList(); err("8b compile-and-execute glRect inside glBegin");
    clear(); glCallList(22); err("8b call");
    printf("  lit %d, (2,2) %08x (10,10) %08x\n", lit(), px(2, 2), px(10, 10));
    /* 9. incomplete primitive then a full one */
    clear();
    glBegin(GL_TRIANGLES); glVertex2f(1, 1); glVertex2f(15, 1); glEnd();
    glBegin(GL_TRIANGLES); glVertex2f(1, 9); glVertex2f(3, 9); glVertex2f(1, 11); glEnd();
    printf("9 two vertices then a triangle: lit %d\n", lit());
    clear();
    glBegin(GL_QUADS); glVertex2f(1, 1); glVertex2f(15, 1); glVertex2f(15, 15); glEnd();
    glBegin(GL_QUADS); glVertex2f(1, 9); glVertex2f(3, 9); glVertex2f(3, 11); glVertex2f(1, 11); glEnd();
    printf("9 three quad vertices then a quad: lit %d\n", lit());
    clear();
    glBegin(GL_LINES); glVertex2f(1, 1.5f); glEnd();
    glBegin(GL_LINES); glVertex2f(1, 9.5f); glVertex2f(5, 9.5f); glEnd();
    printf("9 one line vertex then a line: lit %d\n", lit());
    clear();
    glNewList(23, GL_COMPILE); glBegin(GL_TRIANGLES); glVertex2f(1, 1); glVertex2f(15, 1); glEnd(); glBegin(GL_TRIANGLES); glVertex2f(1, 9); glVertex2f(3, 9); glVertex2f(1, 11); glEnd(); glEndList();
    glCallList(23); printf("9 the same in a list: lit %d\n", lit());
    clear();
    glBegin(GL_TRIANGLE_STRIP); glVertex2f(1, 1); glVertex2f(15, 1); glEnd();
    glBegin(GL_TRIANGLE_STRIP); glVertex2f(1, 9); glVertex2f(3, 9); glVertex2f(1, 11); glEnd();
    printf("9 strip of two then a strip of three: lit %d\n", lit());
    err("end");
    return 0;
}
