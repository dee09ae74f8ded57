/* clause: GL 1.5 §2.9 buffer objects: names, bindings, glBufferData/SubData/GetBufferSubData, glMapBuffer/UnmapBuffer, glGetBufferParameteriv/Pointerv, their errors and defaults; docs/mesa-findings.md "Buffer objects" (probe docs/probes/buffers/p_vbo.c) */
#define GL_GLEXT_PROTOTYPES
#include "case.h"
#include <GL/glext.h>
static void err(const char *what) { printf("%-36s 0x%04x\n", what, glGetError()); while (glGetError()) {} }
static void param(const char *what, GLenum t, GLenum p) {
    GLint v = -7; glGetBufferParameteriv(t, p, &v); printf("%-36s %d\n", what, v); err("  error");
}
static void geti(const char *what, GLenum p) { GLint v = -7; glGetIntegerv(p, &v); printf("%-36s %d\n", what, v); err("  error"); }
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    GLuint b[3] = {0};
    glGenBuffers(-1, b); err("gen -1");
    glGenBuffers(3, b); err("gen 3");
    printf("names %u %u %u\n", b[0], b[1], b[2]);
    printf("is before bind %d\n", glIsBuffer(b[0]));
    glBindBuffer(GL_ARRAY_BUFFER, 0); err("bind 0");
    glBindBuffer(0x1234, b[0]); err("bind bad target");
    glBindBuffer(GL_ARRAY_BUFFER, 77); err("bind ungenerated 77");
    printf("is 77 %d\n", glIsBuffer(77));
    glBindBuffer(GL_ARRAY_BUFFER, b[0]); err("bind b0");
    printf("is b0 %d\n", glIsBuffer(b[0]));
    geti("GL_ARRAY_BUFFER_BINDING", GL_ARRAY_BUFFER_BINDING);
    param("size new", GL_ARRAY_BUFFER, GL_BUFFER_SIZE);
    param("usage new", GL_ARRAY_BUFFER, GL_BUFFER_USAGE);
    param("access new", GL_ARRAY_BUFFER, GL_BUFFER_ACCESS);
    param("mapped new", GL_ARRAY_BUFFER, GL_BUFFER_MAPPED);
    param("bad pname", GL_ARRAY_BUFFER, 0x1234);
    param("bad target", 0x1234, GL_BUFFER_SIZE);
    glBufferData(GL_ARRAY_BUFFER, -1, NULL, GL_STATIC_DRAW); err("data size -1");
    glBufferData(GL_ARRAY_BUFFER, 16, NULL, 0x1234); err("data bad usage");
    glBufferData(0x1234, 16, NULL, GL_STATIC_DRAW); err("data bad target");
    glBufferData(0x1234, -1, NULL, 0x1234); err("data bad target, size, usage");
    float v[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_DYNAMIC_DRAW); err("data 32 bytes");
    param("size", GL_ARRAY_BUFFER, GL_BUFFER_SIZE);
    param("usage", GL_ARRAY_BUFFER, GL_BUFFER_USAGE);
    glBufferSubData(GL_ARRAY_BUFFER, 30, 4, v); err("subdata past end");
    glBufferSubData(GL_ARRAY_BUFFER, -1, 4, v); err("subdata offset -1");
    glBufferSubData(GL_ARRAY_BUFFER, 0, -1, v); err("subdata size -1");
    float w = 42.5f;
    glBufferSubData(GL_ARRAY_BUFFER, 28, 4, &w); err("subdata last float");
    float got[8] = {0};
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 32, got); err("getsubdata");
    printf("got %g %g %g\n", got[0], got[1], got[7]);
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 33, got); err("getsubdata past end");
    printf("unmap unmapped %d\n", glUnmapBuffer(GL_ARRAY_BUFFER)); err("  error");
    printf("map bad access null %d\n", glMapBuffer(GL_ARRAY_BUFFER, 0x1234) == NULL); err("  error");
    float *p = glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE); err("map read-write");
    printf("mapped values %g %g\n", p[0], p[7]);
    p[1] = -3.25f;
    param("mapped", GL_ARRAY_BUFFER, GL_BUFFER_MAPPED);
    param("access", GL_ARRAY_BUFFER, GL_BUFFER_ACCESS);
    void *q = NULL; glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &q); err("pointerv");
    printf("pointer is the mapping %d\n", q == (void *)p);
    q = (void *)8; glGetBufferPointerv(GL_ARRAY_BUFFER, 0x1234, &q); err("pointerv bad pname");
    printf("pointer unwritten %d\n", q == (void *)8);
    printf("map twice null %d\n", glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE) == NULL); err("  error");
    glBufferSubData(GL_ARRAY_BUFFER, 0, 4, v); err("subdata while mapped");
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4, got); err("getsubdata while mapped");
    printf("unmap %d\n", glUnmapBuffer(GL_ARRAY_BUFFER)); err("  error");
    param("mapped after unmap", GL_ARRAY_BUFFER, GL_BUFFER_MAPPED);
    q = (void *)8; glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &q);
    printf("pointer after unmap null %d\n", q == NULL); err("  error");
    glGetBufferSubData(GL_ARRAY_BUFFER, 4, 4, got); printf("written through the map %g\n", got[0]);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, (void *)8); err("vertex pointer offset 8");
    geti("GL_VERTEX_ARRAY_BUFFER_BINDING", GL_VERTEX_ARRAY_BUFFER_BINDING);
    geti("GL_NORMAL_ARRAY_BUFFER_BINDING", GL_NORMAL_ARRAY_BUFFER_BINDING);
    void *vp = NULL; glGetPointerv(GL_VERTEX_ARRAY_POINTER, &vp); printf("vertex pointer %ld\n", (long)(size_t)vp);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[1]); err("bind element b1");
    geti("GL_ELEMENT_ARRAY_BUFFER_BINDING", GL_ELEMENT_ARRAY_BUFFER_BINDING);
    glDeleteBuffers(-1, b); err("delete -1");
    glDeleteBuffers(1, &b[0]); err("delete b0 (bound)");
    geti("array binding after delete", GL_ARRAY_BUFFER_BINDING);
    geti("vertex binding after delete", GL_VERTEX_ARRAY_BUFFER_BINDING);
    vp = NULL; glGetPointerv(GL_VERTEX_ARRAY_POINTER, &vp); printf("vertex pointer after delete %ld\n", (long)(size_t)vp);
    printf("is b0 after delete %d\n", glIsBuffer(b[0]));
    glDisableClientState(GL_VERTEX_ARRAY);
    glBufferData(GL_ARRAY_BUFFER, 4, NULL, GL_STATIC_DRAW); err("data with 0 bound");
    printf("map with 0 bound null %d\n", glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY) == NULL); err("  error");
    param("param with 0 bound", GL_ARRAY_BUFFER, GL_BUFFER_SIZE);
    glBindBuffer(GL_ARRAY_BUFFER, b[2]);
    glBufferData(GL_ARRAY_BUFFER, 0, NULL, GL_STREAM_DRAW); err("data size 0");
    printf("map empty null %d\n", glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY) == NULL); err("  error");
    glBufferData(GL_ARRAY_BUFFER, 8, NULL, GL_STREAM_READ);
    glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY); err("map write-only");
    glBufferData(GL_ARRAY_BUFFER, 8, NULL, GL_STREAM_COPY); err("data while mapped");
    param("mapped after data", GL_ARRAY_BUFFER, GL_BUFFER_MAPPED);
    param("usage after data", GL_ARRAY_BUFFER, GL_BUFFER_USAGE);
    glBegin(GL_POINTS); glBindBuffer(GL_ARRAY_BUFFER, b[2]); glEnd(); err("bind inside begin");
    glBegin(GL_POINTS); glGenBuffers(1, b); glEnd(); err("gen inside begin");
    glBegin(GL_POINTS); printf("is inside begin %d\n", glIsBuffer(b[2])); glEnd(); err("  error");
    glBegin(GL_POINTS); glBufferData(GL_ARRAY_BUFFER, 4, NULL, GL_STATIC_DRAW); glEnd(); err("data inside begin");
    GLenum us[] = {GL_STREAM_DRAW, GL_STREAM_READ, GL_STREAM_COPY, GL_STATIC_DRAW, GL_STATIC_READ,
                   GL_STATIC_COPY, GL_DYNAMIC_DRAW, GL_DYNAMIC_READ, GL_DYNAMIC_COPY};
    for (int i = 0; i < 9; i++) { glBufferData(GL_ARRAY_BUFFER, 4, NULL, us[i]); printf("usage 0x%x ", us[i]); err(""); }
    return case_finish();
}
