/* clause: GL 2.1 §2.11.1 viewport and depth range applied to the raster position (offset viewports, reversed and narrowed depth ranges); docs/mesa-findings.md "Pixel path" §1 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 48);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    float pts[][3] = {{0, 0, 0}, {0.5f, -0.5f, 0.5f}, {-1, 1, -1}, {0.25f, 0.75f, 0.3f}, {1, 1, 1}};
    int vps[][4] = {{0, 0, 64, 48}, {10, 5, 30, 20}, {-8, -4, 33, 17}, {3, 7, 7, 3}};
    double drs[][2] = {{0, 1}, {0.25, 0.75}, {1, 0}, {0.3, 0.3}, {0.1, 0.65}};
    for (int a = 0; a < 4; a++) for (int b = 0; b < 5; b++) {
        glViewport(vps[a][0], vps[a][1], vps[a][2], vps[a][3]); glDepthRange(drs[b][0], drs[b][1]);
        for (int p = 0; p < 5; p++) {
            glRasterPos3fv(pts[p]);
            GLfloat r[4]; glGetFloatv(GL_CURRENT_RASTER_POSITION, r);
            printf("vp %d dr %d p %d: %.9g %.9g %.9g %.9g\n", a, b, p, r[0], r[1], r[2], r[3]);
        }
    }
    return case_finish();
}
