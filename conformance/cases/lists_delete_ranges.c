/* clause: GL 2.1 §5.4 glDeleteLists; Mesa dlist.c _mesa_DeleteLists (names list .. list+range-1 by an unsigned loop: a range whose end wraps past 2^32 deletes nothing), reserved names, list 0; docs/mesa-findings.md "Display lists" */
#include "case.h"
static void show(const char *tag, GLuint from, int n) {
    printf("%s:", tag);
    for (int i = 0; i < n; i++) printf(" %d", glIsList(from + i));
    printf("\n");
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    GLuint b = glGenLists(10);
    show("10 reserved", b, 10);
    glDeleteLists(b + 3, 3);
    show("deleted 3..5", b, 10);
    glNewList(b + 4, GL_COMPILE); glEndList();
    show("list b+4 compiled", b, 10);
    glDeleteLists(b + 9, 0);
    show("range 0", b, 10);
    glDeleteLists(b, -1);
    case_errors("glDeleteLists(b, -1)");
    show("range -1", b, 10);
    glDeleteLists(0, 3);
    show("deleted 0..2", b, 10);
    glNewList(0xFFFFFFF0u, GL_COMPILE); glEndList();
    glNewList(0xFFFFFFFEu, GL_COMPILE); glEndList();
    glDeleteLists(0xFFFFFFF0u, 0x7FFFFFFF);
    printf("glDeleteLists(0xFFFFFFF0, INT_MAX): glIsList(0xFFFFFFF0) %d\n", glIsList(0xFFFFFFF0u));
    glDeleteLists(0xFFFFFFFEu, 2);
    printf("glDeleteLists(0xFFFFFFFE, 2): glIsList(0xFFFFFFFE) %d\n", glIsList(0xFFFFFFFEu));
    glDeleteLists(0xFFFFFFFEu, 1);
    printf("glDeleteLists(0xFFFFFFFE, 1): glIsList(0xFFFFFFFE) %d\n", glIsList(0xFFFFFFFEu));
    glDeleteLists(0xFFFFFFF0u, 15);
    printf("glDeleteLists(0xFFFFFFF0, 15): glIsList(0xFFFFFFF0) %d\n", glIsList(0xFFFFFFF0u));
    show("remaining", b, 10);
    printf("glGenLists(1) after deletions = %u\n", glGenLists(1));
    return case_finish();
}
