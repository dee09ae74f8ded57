/* run: gcc -O1 -o p_state p_state.c -lOSMesa -lGL -lm && LP_NUM_THREADS=0 ./p_state > p_state.out 2>&1
 * glPixelStore (values, rounding, errors, glGet), glDrawBuffer/glReadBuffer on OSMesa, push/pop of
 * GL_PIXEL_MODE_BIT / GL_CLIENT_PIXEL_STORE_BIT, display lists (PixelStore, DrawPixels, Bitmap). */
#include "pp.h"
static const struct { GLenum e; const char *n; } PS[] = {
    {GL_PACK_SWAP_BYTES, "PACK_SWAP_BYTES"}, {GL_PACK_LSB_FIRST, "PACK_LSB_FIRST"}, {GL_PACK_ROW_LENGTH, "PACK_ROW_LENGTH"}, {GL_PACK_IMAGE_HEIGHT, "PACK_IMAGE_HEIGHT"},
    {GL_PACK_SKIP_ROWS, "PACK_SKIP_ROWS"}, {GL_PACK_SKIP_PIXELS, "PACK_SKIP_PIXELS"}, {GL_PACK_SKIP_IMAGES, "PACK_SKIP_IMAGES"}, {GL_PACK_ALIGNMENT, "PACK_ALIGNMENT"},
    {GL_UNPACK_SWAP_BYTES, "UNPACK_SWAP_BYTES"}, {GL_UNPACK_LSB_FIRST, "UNPACK_LSB_FIRST"}, {GL_UNPACK_ROW_LENGTH, "UNPACK_ROW_LENGTH"}, {GL_UNPACK_IMAGE_HEIGHT, "UNPACK_IMAGE_HEIGHT"},
    {GL_UNPACK_SKIP_ROWS, "UNPACK_SKIP_ROWS"}, {GL_UNPACK_SKIP_PIXELS, "UNPACK_SKIP_PIXELS"}, {GL_UNPACK_SKIP_IMAGES, "UNPACK_SKIP_IMAGES"}, {GL_UNPACK_ALIGNMENT, "UNPACK_ALIGNMENT"}};
static const char *bufname(GLint b) {
    switch (b) { case GL_NONE: return "NONE"; case GL_FRONT: return "FRONT"; case GL_BACK: return "BACK"; case GL_FRONT_LEFT: return "FRONT_LEFT";
    case GL_BACK_LEFT: return "BACK_LEFT"; case GL_FRONT_AND_BACK: return "FRONT_AND_BACK"; case GL_LEFT: return "LEFT"; default: { static char s[16]; sprintf(s, "0x%x", b); return s; } }
}
int main(void) {
    ctx_open(32, 32);
    /* 1. pixel store */
    printf("1. glPixelStore defaults (glGetIntegerv / glGetBooleanv / glGetFloatv):\n  ");
    for (int i = 0; i < 16; i++) { GLint v; glGetIntegerv(PS[i].e, &v); printf("%s=%d ", PS[i].n, v); } printf("\n");
    struct { GLenum p; float f; } fs[] = {{GL_UNPACK_ROW_LENGTH, 2.5f}, {GL_UNPACK_ROW_LENGTH, 3.5f}, {GL_UNPACK_ROW_LENGTH, 2.4999f}, {GL_UNPACK_SKIP_ROWS, -0.4f}, {GL_UNPACK_SKIP_ROWS, -0.5f},
        {GL_UNPACK_ALIGNMENT, 1.5f}, {GL_UNPACK_ALIGNMENT, 2.5f}, {GL_UNPACK_ALIGNMENT, 3.4f}, {GL_UNPACK_SWAP_BYTES, 0.4f}, {GL_UNPACK_SWAP_BYTES, 0.5f}, {GL_UNPACK_LSB_FIRST, -7.0f}};
    for (unsigned i = 0; i < sizeof fs / sizeof fs[0]; i++) {
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0); glPixelStorei(GL_UNPACK_SKIP_ROWS, 0); glPixelStorei(GL_UNPACK_ALIGNMENT, 4); glPixelStorei(GL_UNPACK_SWAP_BYTES, 0); glPixelStorei(GL_UNPACK_LSB_FIRST, 0); err();
        glPixelStoref(fs[i].p, fs[i].f); GLenum e = err(); GLint v; glGetIntegerv(fs[i].p, &v); GLfloat fv; glGetFloatv(fs[i].p, &fv);
        printf("  glPixelStoref(%d->%s, %g): %s, value %d (float get %g)\n", fs[i].p, fs[i].p == GL_UNPACK_ROW_LENGTH ? "ROW_LENGTH" : fs[i].p == GL_UNPACK_SKIP_ROWS ? "SKIP_ROWS" : fs[i].p == GL_UNPACK_ALIGNMENT ? "ALIGNMENT" : fs[i].p == GL_UNPACK_SWAP_BYTES ? "SWAP_BYTES" : "LSB_FIRST", fs[i].f, en(e), v, fv);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4); glPixelStorei(GL_UNPACK_SWAP_BYTES, 0); glPixelStorei(GL_UNPACK_LSB_FIRST, 0);
    int al[] = {0, 1, 2, 3, 4, 5, 8, 16, -1};
    printf("  glPixelStorei(PACK_ALIGNMENT, v):"); for (unsigned i = 0; i < 9; i++) { glPixelStorei(GL_PACK_ALIGNMENT, al[i]); GLint v; GLenum e = err(); glGetIntegerv(GL_PACK_ALIGNMENT, &v); printf(" %d->%s(%d)", al[i], e ? en(e) : "ok", v); } printf("\n");
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    for (int i = 0; i < 16; i++) { glPixelStorei(PS[i].e, -1); GLenum e = err(); GLint v; glGetIntegerv(PS[i].e, &v); printf("  %s = -1 -> %s, value %d\n", PS[i].n, en(e), v); glPixelStorei(PS[i].e, PS[i].e == GL_PACK_ALIGNMENT || PS[i].e == GL_UNPACK_ALIGNMENT ? 4 : 0); }
    glPixelStorei(GL_UNPACK_SWAP_BYTES, 7); { GLint v; GLboolean b; glGetIntegerv(GL_UNPACK_SWAP_BYTES, &v); glGetBooleanv(GL_UNPACK_SWAP_BYTES, &b); printf("  SWAP_BYTES = 7 -> int %d bool %d\n", v, b); } glPixelStorei(GL_UNPACK_SWAP_BYTES, 0);
    glPixelStorei(0x1234, 1); printf("  bogus pname -> %s\n", en(err()));
    glBegin(GL_POINTS); glPixelStorei(GL_UNPACK_ALIGNMENT, 1); glEnd(); printf("  inside Begin/End -> %s\n", en(err())); glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    /* 2. draw / read buffer */
    {
        GLint db, rb, aux; GLboolean dbl, st; glGetIntegerv(GL_DRAW_BUFFER, &db); glGetIntegerv(GL_READ_BUFFER, &rb); glGetBooleanv(GL_DOUBLEBUFFER, &dbl); glGetBooleanv(GL_STEREO, &st); glGetIntegerv(GL_AUX_BUFFERS, &aux);
        printf("2. OSMesa: GL_DOUBLEBUFFER %d, STEREO %d, AUX_BUFFERS %d, DRAW_BUFFER %s, READ_BUFFER %s\n", dbl, st, aux, bufname(db), bufname(rb));
        GLenum bs[] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, GL_NONE, GL_LEFT, GL_RIGHT, GL_FRONT_LEFT, GL_FRONT_RIGHT, GL_BACK_LEFT, GL_BACK_RIGHT, GL_AUX0, GL_AUX3, GL_AUX0 + 4, GL_COLOR_ATTACHMENT0, 0x1234};
        const char *bn[] = {"FRONT", "BACK", "FRONT_AND_BACK", "NONE", "LEFT", "RIGHT", "FRONT_LEFT", "FRONT_RIGHT", "BACK_LEFT", "BACK_RIGHT", "AUX0", "AUX3", "AUX0+4", "COLOR_ATTACHMENT0", "bogus"};
        for (unsigned i = 0; i < sizeof bs / sizeof bs[0]; i++) {
            glDrawBuffer(GL_FRONT); glReadBuffer(GL_FRONT); err();
            glDrawBuffer(bs[i]); GLenum e1 = err(); glGetIntegerv(GL_DRAW_BUFFER, &db);
            glReadBuffer(bs[i]); GLenum e2 = err(); glGetIntegerv(GL_READ_BUFFER, &rb);
            /* draw effect: clear red via the current draw buffer, then check front contents */
            glClearColor(0, 0, 0, 0); glDrawBuffer(GL_FRONT); glClear(GL_COLOR_BUFFER_BIT); glDrawBuffer(bs[i]); err();
            glClearColor(1, 0, 0, 1); glClear(GL_COLOR_BUFFER_BIT); glDrawBuffer(GL_FRONT); glReadBuffer(GL_FRONT);
            unsigned c = rd32(1, 1); glFinish();
            printf("   %-18s DrawBuffer -> %-17s (DRAW_BUFFER %-14s) ReadBuffer -> %-17s (READ_BUFFER %-14s) clear reaches front: %s, user buffer %08x\n",
                   bn[i], en(e1), bufname(db), en(e2), bufname(rb), c == 0xff0000ff ? "yes" : "no", ((unsigned *)g_buf)[33]);
        }
        glDrawBuffer(GL_FRONT); glReadBuffer(GL_NONE); { unsigned char p[4]; glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p); printf("   ReadBuffer(NONE) then ReadPixels -> %s; ", en(err())); }
        glCopyPixels(0, 0, 1, 1, GL_COLOR); printf("CopyPixels(COLOR) -> %s; ", en(err()));
        glAccum(GL_LOAD, 1); printf("Accum(LOAD) -> %s\n", en(err()));
        glReadBuffer(GL_FRONT);
        glDrawBuffer(GL_NONE); glWindowPos2i(0, 0); { unsigned char px[4] = {9, 9, 9, 9}; glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); } printf("   DrawBuffer(NONE): DrawPixels -> %s, ", en(err()));
        glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80"); printf("Bitmap -> %s\n", en(err())); glDrawBuffer(GL_FRONT);
        glBegin(GL_POINTS); glDrawBuffer(GL_FRONT); glEnd(); printf("   DrawBuffer inside Begin/End -> %s\n", en(err()));
    }
    /* 3. push/pop attrib */
    {
        glPixelTransferf(GL_RED_SCALE, 2); glPixelZoom(3, 4); glPixelTransferi(GL_MAP_COLOR, 1); glReadBuffer(GL_FRONT); glPixelTransferi(GL_INDEX_SHIFT, 5);
        GLfloat m2[2] = {0.25f, 0.75f}; glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, m2);
        glPushAttrib(GL_PIXEL_MODE_BIT);
        glPixelTransferf(GL_RED_SCALE, 1); glPixelZoom(1, 1); glPixelTransferi(GL_MAP_COLOR, 0); glPixelTransferi(GL_INDEX_SHIFT, 0); glReadBuffer(GL_NONE);
        GLfloat m1[1] = {0.5f}; glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 1, m1);
        glPopAttrib();
        GLfloat rs, zx, zy; GLint mc, is, rb, ms; glGetFloatv(GL_RED_SCALE, &rs); glGetFloatv(GL_ZOOM_X, &zx); glGetFloatv(GL_ZOOM_Y, &zy); glGetIntegerv(GL_MAP_COLOR, &mc); glGetIntegerv(GL_INDEX_SHIFT, &is); glGetIntegerv(GL_READ_BUFFER, &rb); glGetIntegerv(GL_PIXEL_MAP_R_TO_R_SIZE, &ms);
        printf("3. PushAttrib(PIXEL_MODE_BIT)/Pop restores: RED_SCALE %g ZOOM %g,%g MAP_COLOR %d INDEX_SHIFT %d READ_BUFFER %s R_TO_R size %d (maps are not part of PIXEL_MODE_BIT)\n", rs, zx, zy, mc, is, bufname(rb), ms);
        glPixelTransferf(GL_RED_SCALE, 1); glPixelZoom(1, 1); glPixelTransferi(GL_MAP_COLOR, 0); glPixelTransferi(GL_INDEX_SHIFT, 0);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 2); glPixelStorei(GL_PACK_ROW_LENGTH, 9); glPixelStorei(GL_UNPACK_LSB_FIRST, 1); glPixelStorei(GL_PACK_SKIP_IMAGES, 3);
        glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 8); glPixelStorei(GL_PACK_ROW_LENGTH, 0); glPixelStorei(GL_UNPACK_LSB_FIRST, 0); glPixelStorei(GL_PACK_SKIP_IMAGES, 0);
        glPopClientAttrib();
        GLint a, r, l, si; glGetIntegerv(GL_UNPACK_ALIGNMENT, &a); glGetIntegerv(GL_PACK_ROW_LENGTH, &r); glGetIntegerv(GL_UNPACK_LSB_FIRST, &l); glGetIntegerv(GL_PACK_SKIP_IMAGES, &si);
        printf("   PushClientAttrib(CLIENT_PIXEL_STORE_BIT)/Pop restores: UNPACK_ALIGNMENT %d PACK_ROW_LENGTH %d UNPACK_LSB_FIRST %d PACK_SKIP_IMAGES %d\n", a, r, l, si);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4); glPixelStorei(GL_PACK_ROW_LENGTH, 0); glPixelStorei(GL_UNPACK_LSB_FIRST, 0); glPixelStorei(GL_PACK_SKIP_IMAGES, 0);
        GLint d; glGetIntegerv(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, &d); GLint cd; glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &cd); printf("   MAX_CLIENT_ATTRIB_STACK_DEPTH %d, depth now %d; ", d, cd);
        glPopClientAttrib(); printf("extra PopClientAttrib -> %s\n", en(err()));
    }
    /* 4. display lists */
    {
        GLuint l = glGenLists(3);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glNewList(l, GL_COMPILE); glPixelStorei(GL_UNPACK_ALIGNMENT, 1); glEndList();
        GLint a; glGetIntegerv(GL_UNPACK_ALIGNMENT, &a); printf("4. glPixelStorei in GL_COMPILE list: executed immediately? UNPACK_ALIGNMENT now %d; ", a);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4); glCallList(l); glGetIntegerv(GL_UNPACK_ALIGNMENT, &a); printf("after CallList %d\n", a);
        /* DrawPixels in a list: unpacked at compile time with the compile-time unpack state */
        unsigned char img[2 * 2 * 4] = {10, 20, 30, 255, 40, 50, 60, 255, 70, 80, 90, 255, 100, 110, 120, 255};
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4); glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
        glNewList(l + 1, GL_COMPILE); glDrawPixels(1, 2, GL_RGBA, GL_UNSIGNED_BYTE, img); glEndList();
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0); memset(img, 0, sizeof img);
        glClearColor(0, 0, 0, 0); glClear(GL_COLOR_BUFFER_BIT); glWindowPos2i(3, 3); glCallList(l + 1);
        unsigned char p[4]; rd(3, 3, p); printf("   DrawPixels compiled with SKIP_PIXELS 1 (data then zeroed): pixel (3,3) = %d %d %d %d (compile-time unpack: 40 50 60 255)\n", p[0], p[1], p[2], p[3]);
        glPixelTransferf(GL_RED_SCALE, 0.5f); glClear(GL_COLOR_BUFFER_BIT); glWindowPos2i(3, 3); glCallList(l + 1); rd(3, 3, p); glPixelTransferf(GL_RED_SCALE, 1);
        printf("   same list executed with RED_SCALE .5: %d %d %d %d (transfer applied at execution)\n", p[0], p[1], p[2], p[3]);
        glPixelZoom(2, 1); glClear(GL_COLOR_BUFFER_BIT); glWindowPos2i(3, 3); glCallList(l + 1); glPixelZoom(1, 1);
        printf("   executed with zoom 2: (3,3)=%08x (4,3)=%08x (5,3)=%08x\n", rd32(3, 3), rd32(4, 3), rd32(5, 3));
        glNewList(l + 2, GL_COMPILE_AND_EXECUTE); glPixelStorei(GL_PACK_ALIGNMENT, 2); glEndList(); glGetIntegerv(GL_PACK_ALIGNMENT, &a); printf("   PixelStore in COMPILE_AND_EXECUTE list: PACK_ALIGNMENT %d\n", a);
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
        glNewList(l + 2, GL_COMPILE); glDrawPixels(1, 1, 0x1234, GL_UNSIGNED_BYTE, img); GLenum e = err(); glEndList(); glCallList(l + 2); GLenum e2 = err();
        printf("   DrawPixels(bogus format) in list: error at compile %s, at execute %s\n", en(e), en(e2));
        glNewList(l + 2, GL_COMPILE); glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p); e = err(); glEndList(); printf("   glReadPixels inside GL_COMPILE list: executes immediately (error %s)\n", en(e));
    }
    ctx_close();
    return 0;
}
