/* clause: GL 2.1 §5.4 display lists: glPixelStore is not compiled (executes immediately), glDrawPixels and glBitmap images are unpacked at compile time (Mesa keeps a tight copy drawn with the default unpack state), pixel transfer, zoom and the raster position apply at execution; PixelTransfer/PixelZoom/PixelMap are compiled; docs/mesa-findings.md "Pixel path" §3 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 40);
    px_ortho(); px_clear();
    GLubyte img[8 * 8 * 4]; px_fill(img, sizeof img);
    for (int i = 0; i < 64; i++) img[4 * i + 3] = 255;
    GLuint l = glGenLists(4);
    glNewList(l, GL_COMPILE);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2); glPixelStorei(GL_UNPACK_ROW_LENGTH, 8);
    glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glEndList();
    GLint v; glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &v); printf("SKIP_PIXELS after compiling: %d\n", v);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0); glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    memset(img, 0, 16); /* changing the client image after compiling does not matter */
    glWindowPos2i(2, 2); glCallList(l);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1); glWindowPos2i(8, 2); glCallList(l); glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelTransferf(GL_RED_SCALE, 0.5f); glPixelZoom(2, 1); glWindowPos2i(14, 2); glCallList(l);
    glPixelTransferf(GL_RED_SCALE, 1); glPixelZoom(1, 1);
    px_dump("list images: plain, after SKIP_PIXELS 1, with RED_SCALE .5 and zoom 2", 2, 2, 22, 4, 0);
    glNewList(l + 1, GL_COMPILE);
    glPixelTransferf(GL_GREEN_SCALE, 0); glPixelZoom(1, 2); glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 1, (GLfloat[]){0.5f});
    glEndList();
    GLfloat g; glGetFloatv(GL_GREEN_SCALE, &g); printf("GREEN_SCALE after compiling: %g\n", g);
    glCallList(l + 1); glGetFloatv(GL_GREEN_SCALE, &g); GLfloat z[2]; glGetFloatv(GL_ZOOM_Y, z); GLint ms; glGetIntegerv(GL_PIXEL_MAP_I_TO_R_SIZE, &ms);
    printf("after calling: GREEN_SCALE %g ZOOM_Y %g I_TO_R size %d\n", g, z[0], ms);
    glPixelTransferf(GL_GREEN_SCALE, 1); glPixelZoom(1, 1);
    /* A colour-index bitmap image, 13 wide, compiled from a skipped, LSB-first source. */
    GLubyte bits[64]; for (int i = 0; i < 64; i++) bits[i] = (GLubyte)(i * 37 + 11);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 2, (GLfloat[]){0, 1}); glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 1, (GLfloat[]){0});
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 1, (GLfloat[]){0}); glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 1, (GLfloat[]){1});
    glPixelStorei(GL_UNPACK_LSB_FIRST, 1); glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glNewList(l + 2, GL_COMPILE); glDrawPixels(13, 4, GL_COLOR_INDEX, GL_BITMAP, bits); glBitmap(13, 4, 0, 0, 0, 0, bits); glEndList();
    glPixelStorei(GL_UNPACK_LSB_FIRST, 0); glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glWindowPos2i(2, 12); glColor3f(0, 1, 0); glRasterPos2i(2, 12); glWindowPos2i(2, 12);
    glCallList(l + 2);
    px_dump("COLOR_INDEX/BITMAP and glBitmap from a list", 2, 12, 13, 4, 0);
    /* The same list twice: Mesa's image cache keeps the list's copy. */
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 2, (GLfloat[]){1, 0});
    glWindowPos2i(20, 12); glCallList(l + 2);
    px_dump("again after swapping the red map", 20, 12, 13, 4, 0);
    /* GL_COMPILE_AND_EXECUTE draws once. */
    glWindowPos2i(40, 2); glNewList(l + 3, GL_COMPILE_AND_EXECUTE); glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, img); glEndList();
    px_print_rgba("compile and execute", 41, 3);
    px_err("lists");
    px_hash("window", GL_RGBA, 0, 0, 64, 40);
    return case_finish();
}
