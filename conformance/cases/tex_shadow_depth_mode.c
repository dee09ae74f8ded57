/* clause: GL 1.4 §3.8.14 (ARB_shadow) GL_DEPTH_TEXTURE_MODE LUMINANCE, INTENSITY and ALPHA with compare (MODULATE, blending off) and without compare (raw depth as LUMINANCE); /work/probes/texture-sampling/FINDINGS.md §7 (depth compare on the SoA path; 2D reference = r) */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    GLfloat d[64];
    for (int i = 0; i < 64; i++) d[i] = (float)((i * 37) % 64) / 63.0f;
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 8, 8, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d);
    glEnable(GL_TEXTURE_2D);
    glColor4f(0.9f, 0.7f, 0.5f, 0.8f);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE); tx_filter(GL_NEAREST, GL_NEAREST); static const GLenum m[4] = {GL_LUMINANCE, GL_INTENSITY, GL_ALPHA, GL_LUMINANCE}; for (int i = 0; i < 4; i++) { float x0 = (i & 1) * 32, y0 = (i >> 1) * 32; glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, m[i]); glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, i < 3 ? GL_COMPARE_R_TO_TEXTURE : GL_NONE); glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL); glBegin(GL_QUADS); glTexCoord3f(0.013f, 0.021f, 0.05f); glVertex2f(x0, y0); glTexCoord3f(1.013f, 0.021f, 0.35f); glVertex2f(x0 + 31, y0); glTexCoord3f(1.013f, 1.021f, 0.95f); glVertex2f(x0 + 31, y0 + 31); glTexCoord3f(0.013f, 1.021f, 0.65f); glVertex2f(x0, y0 + 31); glEnd(); }
    tx_print_texparam_i("compare mode", GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE);
    tx_print_texparam_i("compare func", GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC);
    tx_print_texparam_i("depth texture mode", GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE);
    tx_err("end");
    return case_finish();
}
