/* clause: GL 2.1 §2.14.7, §3.4.2, §3.5.4 glProvokingVertex(GL_FIRST_VERTEX_CONVENTION) with stippled GL_LINE polygons: the draw module decomposes and clips with the first vertex leading (draw_decompose_tmp.h, draw_pipe_clip.c emit_poly), which sets the edge order and the stipple phase; flat and smooth; docs/mesa-findings.md "line stipple" */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 64);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 92, 0, 64, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glProvokingVertex(GL_FIRST_VERTEX_CONVENTION);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(1, 0x1F3F);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(1, 1, 0);
    glBegin(GL_TRIANGLE_STRIP);
    glVertex2f(2.3f, 2.4f); glVertex2f(4.1f, 28.6f); glVertex2f(24.4f, 3.2f); glVertex2f(27.7f, 29.3f);
    glEnd();
    glColor3f(0, 1, 1);
    glBegin(GL_QUADS);
    glVertex2f(32.2f, 2.4f); glVertex2f(58.6f, 3.3f); glVertex2f(57.2f, 29.1f); glVertex2f(33.3f, 28.2f);
    glEnd();
    glColor3f(1, 0, 1);
    glBegin(GL_POLYGON);
    for (int i = 0; i < 7; i++) glVertex2f(76.3f + 14.2f * cosf(i * 0.8976f), 16.2f + 13.7f * sinf(i * 0.8976f));
    glEnd();
    glColor3f(0.5f, 1, 0.5f);
    glBegin(GL_QUAD_STRIP);
    glVertex2f(3.2f, 35.2f); glVertex2f(4.3f, 61.3f); glVertex2f(24.6f, 36.4f); glVertex2f(23.2f, 60.1f);
    glVertex2f(44.1f, 35.6f); glVertex2f(46.3f, 62.2f);
    glEnd();
    /* Leaves the view volume on the right. */
    glColor3f(1, 0.5f, 0);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(70.2f, 48.4f); glVertex2f(54.3f, 36.1f); glVertex2f(101.6f, 38.2f); glVertex2f(99.2f, 61.7f);
    glVertex2f(55.1f, 62.4f);
    glEnd();
    /* Flat, smooth-coloured, clipped again. */
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLE_STRIP);
    glColor3f(1, 0, 0); glVertex2f(60.2f, 3.4f);
    glColor3f(0, 1, 0); glVertex2f(63.1f, 28.6f);
    glColor3f(0, 0, 1); glVertex2f(96.4f, 4.2f);
    glColor3f(1, 1, 1); glVertex2f(97.7f, 27.3f);
    glEnd();
    return case_finish();
}
