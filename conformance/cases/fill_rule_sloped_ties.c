/* clause: GL 2.1 §3.5.1; mesa-behaviour.md §4.2 sloped edges through pixel centres: left edges include the centre, right edges exclude it (blended to show gaps and double hits) */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    /* a parallelogram split along slope-1 and slope-2 diagonals through centres */
    glColor3f(0.5f, 0, 0);
    glVertex2f(4.5f, 4.5f); glVertex2f(28.5f, 4.5f); glVertex2f(28.5f, 28.5f);
    glColor3f(0, 0.5f, 0);
    glVertex2f(4.5f, 4.5f); glVertex2f(28.5f, 28.5f); glVertex2f(4.5f, 28.5f);
    glColor3f(0, 0, 0.5f);
    glVertex2f(34.5f, 2.5f); glVertex2f(46.5f, 26.5f); glVertex2f(34.5f, 26.5f);
    glColor3f(0.5f, 0.5f, 0);
    glVertex2f(34.5f, 2.5f); glVertex2f(58.5f, 2.5f); glVertex2f(46.5f, 26.5f);
    glColor3f(0, 0.5f, 0.5f);
    glVertex2f(58.5f, 2.5f); glVertex2f(58.5f, 26.5f); glVertex2f(46.5f, 26.5f);
    /* a fan whose spokes have slopes 1/3, 1, 3, -1, -3 through the centre (32.5, 46.5) */
    static const float d[7][2] = {{15, 5}, {15, 15}, {5, 15}, {-5, 15}, {-15, 15}, {-15, 5}, {-15, -15}};
    for (int i = 0; i < 6; i++) {
        glColor3f(0.5f * (i & 1), 0.5f * ((i >> 1) & 1), 0.5f);
        glVertex2f(32.5f, 46.5f);
        glVertex2f(32.5f + d[i][0], 46.5f + d[i][1]);
        glVertex2f(32.5f + d[i + 1][0], 46.5f + d[i + 1][1]);
    }
    glEnd();
    GLubyte *px = malloc(64 * 64 * 4);
    glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, px);
    int over = 0;
    for (int i = 0; i < 64 * 64; i++)
        if (px[4 * i] > 128 || px[4 * i + 1] > 128 || px[4 * i + 2] > 128) over++;
    printf("pixels with a channel hit twice: %d\n", over);
    free(px);
    return case_finish();
}
