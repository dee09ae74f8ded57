/* clause: GL 2.1 §2.8 + §2.14.3 a glColorPointer array drives GL_COLOR_MATERIAL (AMBIENT_AND_DIFFUSE) per vertex, flat-shaded cells via glDrawArrays; mesa-behaviour.md §1.5 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 64, 0, 64, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.25f, 0.25f, 0.25f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_light4(GL_LIGHT0, GL_POSITION, 0.3f, 0.3f, 1, 0);
    lc_flush_material();
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    static float v[16 * 6][3], c[16 * 6][4];
    int n = 0;
    for (int i = 0; i < 16; i++) {
        float x0 = (float)(i % 4) * 16, y0 = (float)(i / 4) * 16;
        float q[6][2] = {{x0, y0}, {x0 + 16, y0}, {x0 + 16, y0 + 16}, {x0, y0}, {x0 + 16, y0 + 16}, {x0, y0 + 16}};
        for (int k = 0; k < 6; k++, n++) {
            v[n][0] = q[k][0];
            v[n][1] = q[k][1];
            v[n][2] = -3;
            c[n][0] = 0.6f * (i % 4) / 3.0f;
            c[n][1] = 0.6f * (i / 4) / 3.0f;
            c[n][2] = k == 2 || k == 5 ? 0.6f : 0.1f; /* only the provoking vertices carry blue 0.8 */
            c[n][3] = 1;
        }
    }
    glNormal3f(0, 0, 1);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, v);
    glColorPointer(4, GL_FLOAT, 0, c);
    glDrawArrays(GL_TRIANGLES, 0, n);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    return case_finish();
}
