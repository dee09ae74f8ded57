/* clause: GL 1.4 §3.8.14 a 1D depth texture with compare (Mesa takes the reference from t, not r, for 1D) and a mipmapped 2D depth texture compared with LINEAR_MIPMAP_NEAREST on a perspective floor; /work/probes/texture-sampling/FINDINGS.md §1, §7 */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GLfloat d[256];
    for (int i = 0; i < 256; i++) d[i] = (float)((i * 53) % 97) / 96.0f;
    GLuint t[2]; glGenTextures(2, t);
    glBindTexture(GL_TEXTURE_1D, t[0]);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_DEPTH_COMPONENT, 16, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_1D);
    glBegin(GL_QUADS);
    glTexCoord3f(0.01f, 0.1f, 0.9f); glVertex2f(0, 0); glTexCoord3f(1.01f, 0.1f, 0.9f); glVertex2f(64, 0);
    glTexCoord3f(1.01f, 0.9f, 0.1f); glVertex2f(64, 24); glTexCoord3f(0.01f, 0.9f, 0.1f); glVertex2f(0, 24);
    glEnd();
    glDisable(GL_TEXTURE_1D);
    glBindTexture(GL_TEXTURE_2D, t[1]);
    for (int l = 0, w = 16; w >= 1; l++, w /= 2) glTexImage2D(GL_TEXTURE_2D, l, GL_DEPTH_COMPONENT16, w, w, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d + l * 7);
    tx_filter(GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL);
    glEnable(GL_TEXTURE_2D);
    glViewport(0, 24, 64, 40); tx_persp_setup();
    glBegin(GL_QUADS);
    glTexCoord3f(0.013f, 0.021f, 0.2f); glVertex3f(-1.93f, -0.97f, -1.05f);
    glTexCoord3f(3.013f, 0.021f, 0.2f); glVertex3f(1.91f, -0.97f, -1.05f);
    glTexCoord3f(3.013f, 3.021f, 0.7f); glVertex3f(1.91f, -0.97f, -30.0f);
    glTexCoord3f(0.013f, 3.021f, 0.7f); glVertex3f(-1.93f, -0.97f, -30.0f);
    glEnd();
    tx_err("end");
    return case_finish();
}
