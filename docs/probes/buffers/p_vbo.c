/* Probe: buffer objects (GL 1.5 §2.9) on Mesa 22.3.6 llvmpipe: errors, queries, drawing.
 * cc -O1 p_vbo.c -lOSMesa -lGL -o p_vbo && ./p_vbo */
#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <string.h>
#include <stdint.h>
static void e(const char *what) { GLenum x = glGetError(); printf("%-48s 0x%04x\n", what, x); while (glGetError()); }
static void qi(const char *what, GLenum p) { GLint v = -7; glGetIntegerv(p, &v); printf("%-48s %d\n", what, v); e("  err"); }
static void bp(const char *what, GLenum t, GLenum p) { GLint v = -7; glGetBufferParameteriv(t, p, &v); printf("%-48s %d (0x%x)\n", what, v, v); e("  err"); }
int main(void) {
    static unsigned char buf[32*32*4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 32, 32);
    GLuint b[4] = {0};
    glGenBuffers(-1, b); e("gen -1");
    glGenBuffers(3, b); e("gen 3"); printf("names %u %u %u\n", b[0], b[1], b[2]);
    printf("isbuffer before bind %d\n", glIsBuffer(b[0])); e("  err");
    glBindBuffer(GL_ARRAY_BUFFER, 0); e("bind array 0");
    glBindBuffer(0x1234, b[0]); e("bind bad target");
    glBindBuffer(GL_ARRAY_BUFFER, 77); e("bind ungenerated 77");
    printf("isbuffer 77 %d\n", glIsBuffer(77)); e("  err");
    glBindBuffer(GL_ARRAY_BUFFER, b[0]); e("bind array b0");
    printf("isbuffer b0 %d\n", glIsBuffer(b[0]));
    qi("GL_ARRAY_BUFFER_BINDING", GL_ARRAY_BUFFER_BINDING);
    bp("size (new)", GL_ARRAY_BUFFER, GL_BUFFER_SIZE);
    bp("usage (new)", GL_ARRAY_BUFFER, GL_BUFFER_USAGE);
    bp("access (new)", GL_ARRAY_BUFFER, GL_BUFFER_ACCESS);
    bp("mapped (new)", GL_ARRAY_BUFFER, GL_BUFFER_MAPPED);
    bp("bad pname", GL_ARRAY_BUFFER, 0x1234);
    bp("bad target", 0x1234, GL_BUFFER_SIZE);
    glBufferData(GL_ARRAY_BUFFER, -1, NULL, GL_STATIC_DRAW); e("data size -1");
    glBufferData(GL_ARRAY_BUFFER, 16, NULL, 0x1234); e("data bad usage");
    glBufferData(0x1234, 16, NULL, GL_STATIC_DRAW); e("data bad target");
    float quad[] = {-0.8f,-0.8f, 0.8f,-0.8f, 0.8f,0.8f, -0.8f,0.8f};
    glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW); e("data ok");
    bp("size", GL_ARRAY_BUFFER, GL_BUFFER_SIZE);
    bp("usage", GL_ARRAY_BUFFER, GL_BUFFER_USAGE);
    glBufferSubData(GL_ARRAY_BUFFER, 30, 4, quad); e("subdata past end");
    glBufferSubData(GL_ARRAY_BUFFER, -1, 4, quad); e("subdata offset -1");
    glBufferSubData(GL_ARRAY_BUFFER, 0, -1, quad); e("subdata size -1");
    glBufferSubData(GL_ARRAY_BUFFER, 28, 4, &quad[7]); e("subdata last 4");
    float got[8] = {0};
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 32, got); e("getsubdata");
    printf("got %g %g .. %g\n", got[0], got[1], got[7]);
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 33, got); e("getsubdata past end");
    glUnmapBuffer(GL_ARRAY_BUFFER); e("unmap not mapped");
    void *p = glMapBuffer(GL_ARRAY_BUFFER, 0x1234); e("map bad access"); printf("p null %d\n", p == NULL);
    p = glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE); e("map rw"); printf("p null %d\n", p == NULL);
    bp("mapped", GL_ARRAY_BUFFER, GL_BUFFER_MAPPED);
    bp("access", GL_ARRAY_BUFFER, GL_BUFFER_ACCESS);
    void *q = (void*)1; glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &q); e("pointerv"); printf("same %d\n", q == p);
    glGetBufferPointerv(GL_ARRAY_BUFFER, 0x1234, &q); e("pointerv bad pname");
    void *p2 = glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE); e("map twice"); printf("p2 null %d\n", p2 == NULL);
    glBufferSubData(GL_ARRAY_BUFFER, 0, 4, quad); e("subdata while mapped");
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4, got); e("getsubdata while mapped");
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, (void*)0); e("vertexpointer offset 0");
    glDrawArrays(GL_QUADS, 0, 4); e("draw while mapped");
    printf("unmap %d\n", glUnmapBuffer(GL_ARRAY_BUFFER)); e("unmap");
    bp("mapped after unmap", GL_ARRAY_BUFFER, GL_BUFFER_MAPPED);
    q = (void*)1; glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &q); printf("ptr after unmap null %d\n", q == NULL); e("  err");
    qi("GL_VERTEX_ARRAY_BUFFER_BINDING", GL_VERTEX_ARRAY_BUFFER_BINDING);
    qi("GL_NORMAL_ARRAY_BUFFER_BINDING", GL_NORMAL_ARRAY_BUFFER_BINDING);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 0.5f, 0.25f);
    glDrawArrays(GL_QUADS, 0, 4); e("draw vbo");
    glFinish();
    printf("pixel center %d %d %d\n", buf[(16*32+16)*4], buf[(16*32+16)*4+1], buf[(16*32+16)*4+2]);
    /* element buffer */
    GLubyte idx[] = {0, 1, 2, 0, 2, 3};
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[1]); e("bind element");
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, 6, idx, GL_STATIC_DRAW); e("element data");
    qi("GL_ELEMENT_ARRAY_BUFFER_BINDING", GL_ELEMENT_ARRAY_BUFFER_BINDING);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, (void*)0); e("drawelements vbo");
    glFinish();
    printf("pixel center %d %d %d\n", buf[(16*32+16)*4], buf[(16*32+16)*4+1], buf[(16*32+16)*4+2]);
    glMapBuffer(GL_ELEMENT_ARRAY_BUFFER, GL_READ_ONLY);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, (void*)0); e("drawelements element mapped");
    glUnmapBuffer(GL_ELEMENT_ARRAY_BUFFER);
    /* element indices out of range of the buffer */
    glDrawElements(GL_TRIANGLES, 12, GL_UNSIGNED_BYTE, (void*)0); e("drawelements past element buffer");
    /* delete bound */
    glDeleteBuffers(1, &b[0]); e("delete b0 (bound)");
    qi("GL_ARRAY_BUFFER_BINDING after delete", GL_ARRAY_BUFFER_BINDING);
    qi("GL_VERTEX_ARRAY_BUFFER_BINDING after delete", GL_VERTEX_ARRAY_BUFFER_BINDING);
    printf("isbuffer b0 after delete %d\n", glIsBuffer(b[0]));
    glDeleteBuffers(-1, b); e("delete -1");
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBufferData(GL_ARRAY_BUFFER, 4, NULL, GL_STATIC_DRAW); e("data with 0 bound");
    p = glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY); e("map with 0 bound");
    bp("param with 0 bound", GL_ARRAY_BUFFER, GL_BUFFER_SIZE);
    glBegin(GL_POINTS); glBindBuffer(GL_ARRAY_BUFFER, b[2]); glEnd(); e("bind inside begin");
    glBegin(GL_POINTS); glGenBuffers(1, b); glEnd(); e("gen inside begin");
    glBegin(GL_POINTS); glIsBuffer(b[2]); glEnd(); e("isbuffer inside begin");
    glBegin(GL_POINTS); glBufferData(GL_ARRAY_BUFFER, 4, NULL, GL_STATIC_DRAW); glEnd(); e("data inside begin");
    /* map a zero-size buffer */
    glBindBuffer(GL_ARRAY_BUFFER, b[2]);
    glBufferData(GL_ARRAY_BUFFER, 0, NULL, GL_STREAM_DRAW); e("data size 0");
    p = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY); e("map size 0"); printf("p null %d\n", p == NULL);
    glUnmapBuffer(GL_ARRAY_BUFFER); e("unmap size 0");
    /* data while mapped */
    glBufferData(GL_ARRAY_BUFFER, 8, NULL, GL_STREAM_DRAW);
    glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    glBufferData(GL_ARRAY_BUFFER, 8, NULL, GL_STREAM_DRAW); e("data while mapped");
    bp("mapped after data", GL_ARRAY_BUFFER, GL_BUFFER_MAPPED);
    /* display list compiles buffer data */
    glUnmapBuffer(GL_ARRAY_BUFFER);
    GLint v = 0; glGetIntegerv(GL_MAX_ELEMENTS_VERTICES, &v); printf("max elements vertices %d\n", v);
    printf("usage ok stream copy %d\n", 0);
    const char *usages[] = {"STREAM_DRAW","STREAM_READ","STREAM_COPY","STATIC_DRAW","STATIC_READ","STATIC_COPY","DYNAMIC_DRAW","DYNAMIC_READ","DYNAMIC_COPY"};
    GLenum us[] = {GL_STREAM_DRAW,GL_STREAM_READ,GL_STREAM_COPY,GL_STATIC_DRAW,GL_STATIC_READ,GL_STATIC_COPY,GL_DYNAMIC_DRAW,GL_DYNAMIC_READ,GL_DYNAMIC_COPY};
    for (int i = 0; i < 9; i++) { glBufferData(GL_ARRAY_BUFFER, 4, NULL, us[i]); printf("%s ", usages[i]); e(""); }
    GLenum targets[] = {GL_PIXEL_PACK_BUFFER, GL_PIXEL_UNPACK_BUFFER, 0x8F36 /*COPY_READ*/, 0x8C8E /*TFB*/, 0x8A11 /*UNIFORM*/, 0x8C2A /*TEXTURE_BUFFER*/};
    for (int i = 0; i < 6; i++) { glBindBuffer(targets[i], b[2]); printf("bind target 0x%x ", targets[i]); e(""); }
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0); glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    printf("ext %s\n", strstr((const char*)glGetString(GL_EXTENSIONS), "GL_ARB_vertex_buffer_object") ? "vbo" : "-");
    return 0;
}
