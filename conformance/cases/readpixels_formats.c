/* clause: GL 2.1 §4.3.2 glReadPixels GL_RGBA/GL_RGB/single channels with GL_UNSIGNED_BYTE and GL_FLOAT, GL_PACK_ALIGNMENT, current without glFinish; mesa-behaviour.md §5 buffer semantics */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor4ub(10, 200, 30, 128); glVertex2f(-1, -1); glVertex2f(0.1f, -1); glVertex2f(-1, 0.1f);
    glEnd();
    GLubyte rgba[4], rgb[3 * 8 * 2], red[4];
    GLfloat f[4];
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    printf("RGBA ub at 0,0: %u %u %u %u\n", rgba[0], rgba[1], rgba[2], rgba[3]);
    glReadPixels(7, 7, 1, 1, GL_RGBA, GL_FLOAT, f);
    printf("RGBA float at 7,7: %.7g %.7g %.7g %.7g\n", f[0], f[1], f[2], f[3]);
    glReadPixels(0, 0, 1, 1, GL_RGB, GL_FLOAT, f);
    printf("RGB float at 0,0: %.7g %.7g %.7g\n", f[0], f[1], f[2]);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    memset(rgb, 0xEE, sizeof rgb);
    glReadPixels(2, 2, 5, 2, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    printf("RGB ub 5x2 align 1:");
    for (int i = 0; i < 32; i++) printf(" %u", rgb[i]);
    printf("\n");
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    memset(rgb, 0xEE, sizeof rgb);
    glReadPixels(2, 2, 5, 2, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    printf("RGB ub 5x2 align 4:");
    for (int i = 0; i < 32; i++) printf(" %u", rgb[i]);
    printf("\n");
    glReadPixels(0, 0, 4, 1, GL_RED, GL_UNSIGNED_BYTE, red);
    printf("GL_RED row 0: %u %u %u %u\n", red[0], red[1], red[2], red[3]);
    glReadPixels(6, 0, 1, 1, GL_ALPHA, GL_FLOAT, f);
    printf("GL_ALPHA float at 6,0: %.7g\n", f[0]);
    glReadPixels(0, 0, 1, 1, GL_BGRA, GL_UNSIGNED_BYTE, rgba);
    printf("BGRA ub at 0,0: %u %u %u %u\n", rgba[0], rgba[1], rgba[2], rgba[3]);
    glReadPixels(0, 0, 1, 1, GL_RGBA, 0x1234, rgba);
    case_errors("glReadPixels bad type");
    glReadPixels(0, 0, 1, 1, 0x1234, GL_UNSIGNED_BYTE, rgba);
    case_errors("glReadPixels bad format");
    return case_finish();
}
