/* Colour-conversion cases (color_conv_*.c): each value is set with one glColor form, read back with
 * glGetFloatv(GL_CURRENT_COLOR) and drawn as one 4×4 square, whose RGBA8 value is printed too.
 * GL 2.1 §2.14 table 2.9 component conversions; mesa-behaviour.md §3 number conversions. */
#ifndef FIXEDGL_COLOR_CONV_H
#define FIXEDGL_COLOR_CONV_H
#include "case.h"
static int cc_index;
static void cc_begin(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    case_window_ortho();
}
/* Call after setting the current colour outside Begin/End. */
static void cc_show(const char *what) {
    GLfloat f[4];
    glGetFloatv(GL_CURRENT_COLOR, f);
    int x = (cc_index % 8) * 4, y = (cc_index / 8) * 4;
    glRectf((float)x, (float)y, x + 4.0f, y + 4.0f);
    GLubyte p[4];
    glReadPixels(x + 1, y + 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    printf("%-34s -> %.7g %.7g %.7g %.7g -> %u %u %u %u\n", what, f[0], f[1], f[2], f[3], p[0], p[1], p[2], p[3]);
    cc_index++;
}
#endif
