/* Every primitive mode drawn from vertex arrays (glDrawArrays or glDrawElements) in a 4×3 grid of 32×32
 * cells, 8 vertices each with distinct colours. GL 2.1 §2.8 vertex arrays, §2.6.1 primitive modes, §2.14.7
 * provoking vertex; mesa-behaviour.md §4.1 (quad split depends on the path). */
#ifndef FIXEDGL_ARRAYS_MODES_H
#define FIXEDGL_ARRAYS_MODES_H
#include "case.h"
static const GLenum am_modes[10] = {GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES,
                                    GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};
/* ring (convex octagon) for loops/fans/polygons, zigzag band for strips, two quads for GL_QUADS */
static const GLfloat am_ring[8][2] = {{16.2f, 1.6f}, {26.1f, 5.8f}, {30.3f, 15.7f}, {26.2f, 25.9f},
                                      {15.8f, 30.4f}, {5.6f, 26.2f}, {1.7f, 16.1f}, {5.8f, 5.7f}};
static const GLfloat am_band[8][2] = {{2.2f, 5.1f}, {3.1f, 26.3f}, {10.8f, 3.2f}, {11.6f, 28.7f},
                                      {20.1f, 4.6f}, {21.3f, 27.1f}, {29.7f, 3.6f}, {29.2f, 27.8f}};
static const GLfloat am_quads[8][2] = {{2.1f, 3.2f}, {14.8f, 2.1f}, {13.7f, 29.1f}, {3.4f, 27.7f},
                                       {17.6f, 4.3f}, {30.1f, 2.6f}, {29.4f, 29.6f}, {18.1f, 26.1f}};
static const GLfloat am_colour[8][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0},
                                        {0, 1, 1}, {1, 0, 1}, {1, 0.5f, 0}, {0.5f, 0, 1}};
static int am_case(int argc, char **argv, GLenum shade, int elements) {
    static const GLushort idx[8] = {0, 1, 2, 3, 4, 5, 6, 7};
    case_begin(argc, argv, 128, 96);
    case_window_ortho();
    glShadeModel(shade);
    glPointSize(2);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(3, GL_FLOAT, 0, am_colour);
    for (int m = 0; m < 10; m++) {
        GLenum mode = am_modes[m];
        const GLfloat(*geom)[2] = mode == GL_TRIANGLE_STRIP || mode == GL_QUAD_STRIP ? am_band
                                  : mode == GL_QUADS                                  ? am_quads
                                                                                     : am_ring;
        int count = mode == GL_TRIANGLES ? 6 : 8;
        glVertexPointer(2, GL_FLOAT, 0, geom);
        glLoadIdentity();
        glTranslatef(32.0f * (m % 4), 32.0f * (m / 4), 0);
        if (elements)
            glDrawElements(mode, count, GL_UNSIGNED_SHORT, idx);
        else
            glDrawArrays(mode, 0, count);
    }
    case_errors("arrays");
    return case_finish();
}
#endif
