/* clause: GL 1.5 §3.4-§3.5/§3.8 points and lines are textured: wide lines and points with texture coordinates interpolated along the line (LINEAR_MIPMAP_LINEAR, LOD from the line's derivatives), a point sampling its vertex texcoord */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT);
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    tx_upload_random_mips(16, 16, 3301); tx_filter(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE); glEnable(GL_TEXTURE_2D);
    glColor3f(1, 0.9f, 0.8f);
    for (int w = 1; w <= 3; w++) {
        glLineWidth((float)w);
        glBegin(GL_LINES);
        glTexCoord2f(0.013f, 0.1f * w); glVertex2f(2.3f, 4.2f + 12 * w);
        glTexCoord2f(3.5f * w, 0.2f * w + 0.3f); glVertex2f(61.7f, 9.6f + 12 * w);
        glEnd();
    }
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < 6; i++) { glTexCoord2f(0.37f * i, 0.11f * i); glVertex2f(3.5f + 11.3f * i, 56.2f - (i & 1) * 5.1f); }
    glEnd();
    glPointSize(4);
    glBegin(GL_POINTS);
    for (int i = 0; i < 8; i++) { glTexCoord2f(0.125f * i + 0.03f, 0.7f - 0.05f * i); glVertex2f(5.5f + 7.1f * i, 5.5f); }
    glEnd();
    return case_finish();
}
