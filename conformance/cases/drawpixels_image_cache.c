/* clause: GL 2.1 §3.6.4 as Mesa 22.3.6 implements it: st_DrawPixels caches the textures of its last four images by (pointer, size, format, type, first w*h*bpp bytes), so a redraw after changing UNPACK_ALIGNMENT, LSB_FIRST, the index maps or DEPTH_SCALE reuses the old texture, GL_BITMAP images (bpp 0) match whatever their bits; clipped, skipped and byte-swapped draws are not looked up; docs/mesa-findings.md "Pixel path" §3 */
#include "pixel.h"
static GLubyte img[4 * 8 * 8];
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 48);
    px_ortho(); px_clear();
    px_fill(img, sizeof img);
    /* Palette animation: the same colour-index buffer redrawn after a map change. */
    GLfloat r0[4] = {1, 0, 0, 1}, r1[4] = {0, 1, 1, 0};
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, r0); glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 4, r1);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 4, r0); glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 1, (GLfloat[]){1});
    glWindowPos2i(2, 2); glDrawPixels(8, 8, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, img);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, r1);
    glWindowPos2i(12, 2); glDrawPixels(8, 8, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, img);
    static GLubyte copy[64]; memcpy(copy, img, 64);
    glWindowPos2i(22, 2); glDrawPixels(8, 8, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, copy);
    printf("CI redraw after a map change, same pointer: %s; a copy: %s\n",
           px_u32(3, 3) == px_u32(13, 3) && px_u32(6, 7) == px_u32(16, 7) ? "old colours" : "new colours",
           px_u32(3, 3) == px_u32(23, 3) && px_u32(6, 7) == px_u32(26, 7) ? "old colours" : "new colours");
    /* Alignment: an RGB 3x3 image drawn with alignment 1, then 4 (same first 27 bytes). */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glWindowPos2i(32, 2); glDrawPixels(3, 3, GL_RGB, GL_UNSIGNED_BYTE, img + 100);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glWindowPos2i(36, 2); glDrawPixels(3, 3, GL_RGB, GL_UNSIGNED_BYTE, img + 100);
    printf("alignment 1 then 4: row 2 %s\n", px_u32(32, 4) == px_u32(36, 4) ? "reused" : "re-read");
    /* GL_BITMAP: bpp 0, any bits at the same pointer match. */
    GLubyte bits[8] = {0xff, 0, 0xff, 0, 0xff, 0, 0xff, 0};
    glWindowPos2i(42, 2); glDrawPixels(8, 8, GL_COLOR_INDEX, GL_BITMAP, bits);
    memset(bits, 0xaa, 8);
    glWindowPos2i(52, 2); glDrawPixels(8, 8, GL_COLOR_INDEX, GL_BITMAP, bits);
    px_dump("bitmap images: the second (bits 0xaa) reuses the first", 42, 2, 18, 8, 0);
    /* Depth scale: cached depth textures keep the old scale. */
    GLfloat z[16]; for (int i = 0; i < 16; i++) z[i] = 0.25f + 0.03125f * i;
    glEnable(GL_DEPTH_TEST); glDepthFunc(GL_ALWAYS);
    glWindowPos2i(2, 20); glDrawPixels(4, 4, GL_DEPTH_COMPONENT, GL_FLOAT, z);
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    glWindowPos2i(8, 20); glDrawPixels(4, 4, GL_DEPTH_COMPONENT, GL_FLOAT, z);
    glPixelTransferf(GL_DEPTH_SCALE, 1);
    glDisable(GL_DEPTH_TEST);
    printf("depth after DEPTH_SCALE .5 from the cache: %06x %06x\n", px_depth(3, 21), px_depth(9, 21));
    /* Eviction: four other images push the first one out. */
    GLubyte pal[5][16];
    for (int k = 0; k < 5; k++) px_fill(pal[k], 16);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, r0);
    glWindowPos2i(20, 20); glDrawPixels(4, 4, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, pal[0]);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, r1);
    for (int k = 1; k < 5; k++) { glWindowPos2i(20 + 5 * k, 30); glDrawPixels(4, 4, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, pal[k]); }
    glWindowPos2i(26, 20); glDrawPixels(4, 4, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, pal[0]);
    printf("after four other images: %s\n", px_u32(20, 20) == px_u32(26, 20) && px_u32(23, 23) == px_u32(29, 23) ? "cached" : "evicted");
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, r0);
    glWindowPos2i(32, 20); glDrawPixels(4, 4, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, pal[4]);
    printf("the newest survives: %s\n", px_u32(32, 20) == px_u32(40, 30) && px_u32(35, 23) == px_u32(43, 33) ? "cached" : "evicted");
    /* A clipped (top edge) draw is another size: not found (r0 colours, the cached texture has r1's). */
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, r0);
    glWindowPos2i(1, 46); glDrawPixels(4, 4, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, pal[4]);
    printf("clipped draw: %s\n", px_u32(1, 46) == px_u32(32, 20) ? "cached" : "new colours");
    glPixelStorei(GL_UNPACK_SWAP_BYTES, 1);
    glWindowPos2i(50, 20); glDrawPixels(4, 4, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, pal[4]);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, 0);
    printf("byte-swapped draw: %s\n", px_u32(51, 21) == px_u32(34, 21) ? "cached" : "new colours");
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, r0);
    glWindowPos2i(56, 20); glDrawPixels(4, 4, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, pal[4]);
    printf("after the swapped draw was cached: %s\n", px_u32(57, 21) == px_u32(51, 21) ? "the swapped texture" : "new colours");
    px_err("draws");
    px_hash("window", GL_RGBA, 0, 0, 64, 48);
    return case_finish();
}
