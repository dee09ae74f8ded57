/* clause: GL 1.4 §3.8.14 with ARB_texture_rg (llvmpipe): GL_DEPTH_TEXTURE_MODE GL_RED is accepted and samples (d, 0, 0, 1); with compare, MODULATE and REPLACE see a RED base format (texstate.c:546, texparam.c:519) */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    GLfloat d[64];
    for (int i = 0; i < 64; i++) d[i] = (float)((i * 37) % 64) / 63.0f;
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 8, 8, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d);
    tx_filter(GL_NEAREST, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_RED); tx_err("DEPTH_TEXTURE_MODE RED");
    tx_print_texparam_i("depth texture mode", GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE);
    glEnable(GL_TEXTURE_2D);
    glColor4f(0.9f, 0.7f, 0.5f, 0.8f);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    tx_quad(1, 1, 31, 31, 0.013f, 0.021f, 1.013f, 1.021f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBegin(GL_QUADS);
    glTexCoord3f(0.013f, 0.021f, 0.05f); glVertex2f(33, 1); glTexCoord3f(1.013f, 0.021f, 0.35f); glVertex2f(63, 1);
    glTexCoord3f(1.013f, 1.021f, 0.95f); glVertex2f(63, 31); glTexCoord3f(0.013f, 1.021f, 0.65f); glVertex2f(33, 31);
    glEnd();
    return case_finish();
}
