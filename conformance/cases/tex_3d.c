/* clause: GL 1.2 §3.8 3D textures: glTexImage3D, NEAREST and LINEAR (trilinear across slices), r from glTexCoord3f, REPEAT/CLAMP_TO_EDGE/MIRRORED_REPEAT on r, 3D wins over 2D/1D; /work/probes/texture-sampling/FINDINGS.md §6 */
#include "tex.h"
static void quad3(float x0, float y0, float x1, float y1, float r0, float r1) {
    glBegin(GL_QUADS);
    glTexCoord3f(-0.11f, -0.07f, r0); glVertex2f(x0, y0);
    glTexCoord3f(1.13f, -0.07f, r0); glVertex2f(x1, y0);
    glTexCoord3f(1.13f, 1.09f, r1); glVertex2f(x1, y1);
    glTexCoord3f(-0.11f, 1.09f, r1); glVertex2f(x0, y1);
    glEnd();
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT);
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_3D, t);
    GLubyte *p = tx_random_rgba(4, 4, 4, 131);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
    tx_print_level(GL_TEXTURE_3D, 0);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST); glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D); glEnable(GL_TEXTURE_3D);
    quad3(1, 1, 31, 31, 0.05f, 0.93f);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR); glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    quad3(33, 1, 63, 31, -0.3f, 1.4f);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    quad3(1, 33, 31, 63, -0.3f, 1.4f);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_MIRRORED_REPEAT);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    quad3(33, 33, 63, 63, -1.3f, 2.1f);
    tx_print_texparam_i("wrap r", GL_TEXTURE_3D, GL_TEXTURE_WRAP_R);
    free(p);
    return case_finish();
}
