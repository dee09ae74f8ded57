/* clause: GL 2.1 §2.13, §2.11 the raster position's transform, perspective divide and viewport in f32 (unfused, Mesa's operation order) over random matrices, viewports and depth ranges; docs/mesa-findings.md "Pixel path" §1 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 48);
    int valid = 0;
    for (int k = 0; k < 300; k++) {
        float mv[16], pr[16], v[4];
        for (int i = 0; i < 16; i++) { mv[i] = px_frand(-2, 2); pr[i] = px_frand(-2, 2); }
        mv[15] = px_frand(0.5f, 2); pr[15] = px_frand(2, 4);
        for (int i = 0; i < 3; i++) v[i] = px_frand(-1, 1);
        v[3] = px_frand(0.5f, 2);
        glViewport(px_rand() % 20, px_rand() % 20, 5 + px_rand() % 50, 5 + px_rand() % 40);
        glDepthRange(px_frand(0, 1), px_frand(0, 1));
        glMatrixMode(GL_PROJECTION); glLoadMatrixf(pr); glMatrixMode(GL_MODELVIEW); glLoadMatrixf(mv);
        glRasterPos4fv(v);
        GLboolean ok; GLfloat p[4], d; glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &ok);
        glGetFloatv(GL_CURRENT_RASTER_POSITION, p); glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &d);
        if (ok) { valid++; printf("%3d: %.9g %.9g %.9g %.9g dist %.9g\n", k, p[0], p[1], p[2], p[3], d); }
        else printf("%3d: invalid\n", k);
    }
    printf("%d valid\n", valid);
    return case_finish();
}
