/* clause: GL 2.1 §2.8 gl*Pointer errors in Mesa's order (varray.c update_array): a negative stride records GL_INVALID_VALUE and the pointer is still set unless the type (GL_INVALID_ENUM) or then the size (GL_INVALID_VALUE) is wrong; the first error is kept; glGetPointerv shows whether the pointer changed */
#define GL_GLEXT_PROTOTYPES
#include "case.h"
#include <GL/glext.h>
static float d[64];
#define T(call) do { RESET; glGetError(); call; GLenum e = glGetError(); void *p = 0; glGetPointerv(PN, &p); printf("%-58s 0x%04x ptr %s\n", #call, e, p == (void*)(d+1) ? "set" : p == (void*)d ? "old" : "other"); } while (0)
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
#define PN GL_VERTEX_ARRAY_POINTER
#define RESET glVertexPointer(3, GL_FLOAT, 0, d)
    glVertexPointer(3, GL_FLOAT, 0, d);
    T(glVertexPointer(5, 0x1234, 0, d+1));
    T(glVertexPointer(5, GL_FLOAT, 0, d+1));
    T(glVertexPointer(3, 0x1234, -4, d+1));
    T(glVertexPointer(5, GL_FLOAT, -4, d+1));
    T(glVertexPointer(3, GL_FLOAT, -4, d+1));
    T(glVertexPointer(3, GL_UNSIGNED_BYTE, 0, d+1));
    T(glVertexPointer(1, GL_FLOAT, 0, d+1));
#undef PN
#undef RESET
#define RESET glColorPointer(3, GL_FLOAT, 0, d)
#define PN GL_COLOR_ARRAY_POINTER
    glColorPointer(3, GL_FLOAT, 0, d);
    T(glColorPointer(5, 0x1234, 0, d+1));
    T(glColorPointer(2, GL_FLOAT, 0, d+1));
    T(glColorPointer(3, 0x1234, -4, d+1));
    T(glColorPointer(3, GL_FLOAT, -4, d+1));
    T(glColorPointer(5, GL_FLOAT, -4, d+1));
#undef PN
#undef RESET
#define RESET glSecondaryColorPointer(3, GL_FLOAT, 0, d)
#define PN GL_SECONDARY_COLOR_ARRAY_POINTER
    glSecondaryColorPointer(3, GL_FLOAT, 0, d);
    T(glSecondaryColorPointer(5, 0x1234, 0, d+1));
    T(glSecondaryColorPointer(2, GL_FLOAT, 0, d+1));
    T(glSecondaryColorPointer(3, GL_FLOAT, -4, d+1));
    T(glSecondaryColorPointer(3, 0x1234, -4, d+1));
#undef PN
#undef RESET
#define RESET glNormalPointer(GL_FLOAT, 0, d)
#define PN GL_NORMAL_ARRAY_POINTER
    glNormalPointer(GL_FLOAT, 0, d);
    T(glNormalPointer(0x1234, -4, d+1));
    T(glNormalPointer(GL_FLOAT, -4, d+1));
#undef PN
#undef RESET
#define RESET glFogCoordPointer(GL_FLOAT, 0, d)
#define PN GL_FOG_COORD_ARRAY_POINTER
    glFogCoordPointer(GL_FLOAT, 0, d);
    T(glFogCoordPointer(0x1234, -4, d+1));
    T(glFogCoordPointer(GL_FLOAT, -4, d+1));
    T(glFogCoordPointer(GL_INT, 0, d+1));
    return case_finish();
}
