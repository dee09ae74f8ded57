/* clause: GL 2.1 §6.1.14 table 6.17 glPushAttrib(GL_PIXEL_MODE_BIT) saves scales, biases, MAP_*, INDEX_*, zoom and READ_BUFFER but not the maps; glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT) saves all pack and unpack state; GL_CURRENT_BIT holds the raster position; ALL_ATTRIB_BITS; stack depths; docs/mesa-findings.md "Pixel path" §9 */
#include "pixel.h"
static void state(const char *what) {
    GLfloat rs, db, zx, zy; GLint ms, is, rb, pa, ura, ups, mapsz, sb; GLfloat rp[4];
    glGetFloatv(GL_RED_SCALE, &rs); glGetFloatv(GL_DEPTH_BIAS, &db); glGetFloatv(GL_ZOOM_X, &zx); glGetFloatv(GL_ZOOM_Y, &zy);
    glGetIntegerv(GL_MAP_STENCIL, &ms); glGetIntegerv(GL_INDEX_SHIFT, &is); glGetIntegerv(GL_READ_BUFFER, &rb);
    glGetIntegerv(GL_PACK_ALIGNMENT, &pa); glGetIntegerv(GL_UNPACK_ROW_LENGTH, &ura); glGetIntegerv(GL_UNPACK_SKIP_IMAGES, &ups);
    glGetIntegerv(GL_PIXEL_MAP_R_TO_R_SIZE, &mapsz); glGetIntegerv(GL_UNPACK_SWAP_BYTES, &sb); glGetFloatv(GL_CURRENT_RASTER_POSITION, rp);
    printf("%s: RED_SCALE %g DEPTH_BIAS %g ZOOM %g,%g MAP_STENCIL %d INDEX_SHIFT %d READ_BUFFER 0x%x | PACK_ALIGNMENT %d UNPACK_ROW_LENGTH %d SKIP_IMAGES %d SWAP %d | R_TO_R size %d | raster %g,%g\n",
           what, rs, db, zx, zy, ms, is, rb, pa, ura, ups, sb, mapsz, rp[0], rp[1]);
}
static void change(void) {
    glPixelTransferf(GL_RED_SCALE, 2); glPixelTransferf(GL_DEPTH_BIAS, 0.5f); glPixelZoom(3, -1); glPixelTransferi(GL_MAP_STENCIL, 1);
    glPixelTransferi(GL_INDEX_SHIFT, 4); glReadBuffer(GL_BACK); glPixelStorei(GL_PACK_ALIGNMENT, 1); glPixelStorei(GL_UNPACK_ROW_LENGTH, 9);
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, 2); glPixelStorei(GL_UNPACK_SWAP_BYTES, 1); glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, (GLfloat[]){0, 1, 0, 1});
    glWindowPos2i(5, 6);
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    state("initial");
    glPushAttrib(GL_PIXEL_MODE_BIT); change(); state("changed"); glPopAttrib(); state("pop PIXEL_MODE_BIT");
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT); change(); glPopClientAttrib(); state("pop CLIENT_PIXEL_STORE_BIT");
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT); change(); glPopClientAttrib(); state("pop CLIENT_VERTEX_ARRAY_BIT");
    glPushAttrib(GL_CURRENT_BIT); glWindowPos2i(1, 2); glPopAttrib(); state("pop CURRENT_BIT");
    glPushAttrib(GL_ALL_ATTRIB_BITS); glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS); change(); glWindowPos2i(7, 7);
    glPopClientAttrib(); glPopAttrib(); state("pop ALL");
    int n = 0; while (glGetError() == GL_NO_ERROR && n < 40) { glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT); n++; }
    printf("client pushes until an error: %d\n", n);
    for (int i = 0; i < n; i++) glPopClientAttrib();
    glPopClientAttrib(); px_err("extra pop");
    GLint d; glGetIntegerv(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, &d); printf("MAX_CLIENT_ATTRIB_STACK_DEPTH %d\n", d);
    glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &d); printf("CLIENT_ATTRIB_STACK_DEPTH %d\n", d);
    GLuint l = glGenLists(1); glNewList(l, GL_COMPILE); glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT); glPixelStorei(GL_PACK_ALIGNMENT, 2); glEndList();
    glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &d); GLint pa; glGetIntegerv(GL_PACK_ALIGNMENT, &pa);
    printf("after compiling PushClientAttrib + PixelStore: depth %d PACK_ALIGNMENT %d\n", d, pa);
    glPopClientAttrib(); px_err("pop after that");
    return case_finish();
}
