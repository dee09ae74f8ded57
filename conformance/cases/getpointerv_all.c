/* clause: GL 2.1 §6.1.11 glGetPointerv; Mesa getstring.c _get_vao_pointerv: every array pointer, GL_FEEDBACK_BUFFER_POINTER and GL_SELECTION_BUFFER_POINTER; a NULL params returns without an error; docs/mesa-findings.md "Between glBegin and glEnd" */
#include "case.h"
static GLfloat data[64];
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    GLfloat fb[16]; GLuint sel[16];
    void *p = (void *)1;
    glGetPointerv(GL_FEEDBACK_BUFFER_POINTER, &p); printf("feedback pointer before: %s\n", p == NULL ? "NULL" : "set");
    glGetPointerv(GL_SELECTION_BUFFER_POINTER, &p); printf("selection pointer before: %s\n", p == NULL ? "NULL" : "set");
    glFeedbackBuffer(16, GL_2D, fb); glSelectBuffer(16, sel);
    glGetPointerv(GL_FEEDBACK_BUFFER_POINTER, &p); printf("feedback pointer is the buffer: %d\n", p == (void *)fb);
    glGetPointerv(GL_SELECTION_BUFFER_POINTER, &p); printf("selection pointer is the buffer: %d\n", p == (void *)sel);
    glFeedbackBuffer(-1, GL_2D, data); case_errors("glFeedbackBuffer(-1)");
    glGetPointerv(GL_FEEDBACK_BUFFER_POINTER, &p); printf("after a failed glFeedbackBuffer: still the buffer %d\n", p == (void *)fb);
    glVertexPointer(3, GL_FLOAT, 0, data); glNormalPointer(GL_FLOAT, 0, data + 1); glColorPointer(4, GL_FLOAT, 0, data + 2);
    glSecondaryColorPointer(3, GL_FLOAT, 0, data + 3);
    GLenum pn[] = {GL_VERTEX_ARRAY_POINTER, GL_NORMAL_ARRAY_POINTER, GL_COLOR_ARRAY_POINTER, GL_SECONDARY_COLOR_ARRAY_POINTER};
    for (int k = 0; k < 4; k++) { glGetPointerv(pn[k], &p); printf("array pointer %d: data + %d\n", k, (int)((GLfloat *)p - data)); }
    GLenum unset[] = {GL_INDEX_ARRAY_POINTER, GL_EDGE_FLAG_ARRAY_POINTER, GL_FOG_COORD_ARRAY_POINTER, GL_TEXTURE_COORD_ARRAY_POINTER};
    for (int k = 0; k < 4; k++) { p = (void *)1; glGetPointerv(unset[k], &p); printf("unset pointer 0x%04x: %s\n", unset[k], p == NULL ? "NULL" : "set"); }
    case_errors("queries");
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, NULL); case_errors("glGetPointerv(NULL)");
    p = (void *)1; glGetPointerv(GL_VERTEX_ARRAY_SIZE, &p); case_errors("glGetPointerv(bad pname)");
    printf("output after a bad pname: %s\n", p == (void *)1 ? "unchanged" : "written");
    return case_finish();
}
