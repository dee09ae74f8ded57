/* clause: GL 2.1 §3.4.1 diamond-exit rule for x-major lines drawn left to right whose last vertex lies exactly on a pixel-centre column; mesa-behaviour.md §4.4 llvmpipe lines (lp_setup_line.c: will_draw_end includes x2diff == 0; docs/mesa-findings.md "Line end on a pixel-centre column") */
#include "case.h"
/* The twelve lines of 3000 random ones (probes: raster-extras line_validate) on which the
 * rule decides a pixel, in 64 x 64 window coordinates, with their widths. */
static const float lines[12][5] = {
    {9, 6.5f, 43.5f, 18, 1},           {23.5f, 47.5f, 41.5f, 62.5f, 1},
    {4, 54.5f, 29.5f, 59, 1},          {12.5f, 11.5f, 42.5f, 29, 1},
    {1.25f, 60.25f, 12.5f, 62.5f, 2},  {29.5f, 56.5f, 54.5f, 59, 1},
    {4.5f, 42.25f, 19.5f, 41, 2},      {4.5f, 47.25f, 30.5f, 39.75f, 2},
    {24.5f, 56.5f, 49.5f, 54, 1},      {17.5f, 13.5f, 41.5f, 21.5f, 2},
    {5.578125f, 47.84375f, 47.5f, 8.28125f, 3}, {11, 6.5f, 51.5f, 5, 1},
};
int main(int argc, char **argv) {
    case_begin(argc, argv, 128, 128);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 64, 0, 64, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    for (int i = 0; i < 12; i++) {
        int tile = i / 3;
        glViewport((tile % 2) * 64, (tile / 2) * 64, 64, 64);
        glLineWidth(lines[i][4]);
        glColor3f(i % 3 == 0, i % 3 == 1, i % 3 == 2);
        glBegin(GL_LINES);
        glVertex2f(lines[i][0], lines[i][1]);
        glVertex2f(lines[i][2], lines[i][3]);
        glEnd();
    }
    return case_finish();
}
