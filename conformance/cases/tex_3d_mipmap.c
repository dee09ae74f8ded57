/* clause: GL 1.2 §3.8.8 3D mipmaps: each level halves width, height and depth (4×8×2 chain), LINEAR_MIPMAP_LINEAR on a perspective floor with r varying; /work/probes/texture-sampling/FINDINGS.md §6 */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    tx_persp_setup();
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_3D, t);
    int w = 8, h = 8, d = 4;
    for (int l = 0;; l++) {
        GLubyte *p = tx_random_rgba(w, h, d, 141 + l);
        glTexImage3D(GL_TEXTURE_3D, l, GL_RGBA8, w, h, d, 0, GL_RGBA, GL_UNSIGNED_BYTE, p); free(p);
        if (w == 1 && h == 1 && d == 1) break;
        w = w > 1 ? w / 2 : 1; h = h > 1 ? h / 2 : 1; d = d > 1 ? d / 2 : 1;
    }
    tx_print_level(GL_TEXTURE_3D, 3);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_3D);
    glBegin(GL_QUADS);
    glTexCoord3f(0.013f, 0.021f, 0.1f); glVertex3f(-1.93f, -0.97f, -1.05f);
    glTexCoord3f(4.013f, 0.021f, 0.1f); glVertex3f(1.91f, -0.97f, -1.05f);
    glTexCoord3f(4.013f, 4.021f, 0.8f); glVertex3f(1.91f, -0.97f, -30.0f);
    glTexCoord3f(0.013f, 4.021f, 0.8f); glVertex3f(-1.93f, -0.97f, -30.0f);
    glEnd();
    tx_err("end");
    return case_finish();
}
