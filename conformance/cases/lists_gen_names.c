/* clause: GL 2.1 §5.4 glGenLists/glIsList; Mesa dlist.c _mesa_GenLists with hash.c _mesa_HashFindFreeKeyBlock (one above the highest name ever used, else the first free run from 1); docs/mesa-findings.md "Display lists" */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    printf("glGenLists(1) = %u\n", glGenLists(1));
    printf("glGenLists(3) = %u\n", glGenLists(3));
    glNewList(100, GL_COMPILE); glEndList();
    printf("after list 100: glGenLists(1) = %u\n", glGenLists(1));
    glDeleteLists(100, 2);
    printf("after deleting 100..101: glGenLists(2) = %u, glIsList(100) %d\n", glGenLists(2), glIsList(100));
    glNewList(5000, GL_COMPILE);
    printf("while compiling 5000: glGenLists(1) = %u, glIsList(5000) %d\n", glGenLists(1), glIsList(5000));
    glEndList();
    printf("after glEndList: glGenLists(1) = %u, glIsList(5000) %d glIsList(4999) %d\n", glGenLists(1), glIsList(5000), glIsList(4999));
    glNewList(0xFFFFFFF0u, GL_COMPILE); glEndList();
    printf("after list 0xFFFFFFF0: glGenLists(1) = %u\n", glGenLists(1));
    printf("then glGenLists(100) = %u (first free run)\n", glGenLists(100));
    printf("then glGenLists(2) = %u\n", glGenLists(2));
    printf("glGenLists(0) = %u\n", glGenLists(0));
    case_errors("generating");
    printf("glGenLists(-1) = %u\n", glGenLists(-1));
    case_errors("glGenLists(-1)");
    printf("glIsList(0) %d glIsList(2) %d glIsList(4) %d glIsList(5) %d\n", glIsList(0), glIsList(2), glIsList(4), glIsList(5));
    return case_finish();
}
