/* clause: GL 2.1 §2.8 + §2.14.1 normals from a glNormalPointer array (glDrawArrays GL_TRIANGLES) are lit like immediate-mode normals; mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.3f, 0.6f, 0.8f, 1);
    lc_mat4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 15.0f);
    lc_light4(GL_LIGHT0, GL_POSITION, 1, 1, 1, 0);
    enum { SL = 24, ST = 16 };
    static float vtx[SL * ST * 6][3], nrm[SL * ST * 6][3];
    int n = 0;
    for (int i = 0; i < ST; i++)
        for (int j = 0; j < SL; j++) {
            double t0 = M_PI * i / ST, t1 = M_PI * (i + 1) / ST, p0 = 2 * M_PI * j / SL, p1 = 2 * M_PI * (j + 1) / SL;
            double q[4][3] = {{sin(t0) * cos(p0), cos(t0), sin(t0) * sin(p0)}, {sin(t1) * cos(p0), cos(t1), sin(t1) * sin(p0)},
                              {sin(t1) * cos(p1), cos(t1), sin(t1) * sin(p1)}, {sin(t0) * cos(p1), cos(t0), sin(t0) * sin(p1)}};
            static const int tri[6] = {0, 2, 1, 0, 3, 2};
            for (int k = 0; k < 6; k++, n++)
                for (int c = 0; c < 3; c++) {
                    vtx[n][c] = (float)q[tri[k]][c];
                    nrm[n][c] = (float)q[tri[k]][c];
                }
        }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, vtx);
    glNormalPointer(GL_FLOAT, 0, nrm);
    glTranslatef(0, 0, -3);
    glDrawArrays(GL_TRIANGLES, 0, n);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    return case_finish();
}
