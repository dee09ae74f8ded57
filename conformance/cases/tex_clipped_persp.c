/* clause: GL 1.5 §2.12/§3.8 texture coordinates of vertices made by near-plane and frustum clipping are interpolated in clip space, so the texture stays perspective-correct across the cut (REPEAT, LINEAR_MIPMAP_NEAREST) */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 6);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    tx_upload_random_mips(16, 16, 3401); tx_filter(GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE); glEnable(GL_TEXTURE_2D);
    glBegin(GL_TRIANGLES);
    glTexCoord2f(0.02f, 0.01f); glVertex3f(-1.7f, -0.8f, 0.5f);   /* behind the near plane */
    glTexCoord2f(4.03f, 0.05f); glVertex3f(2.1f, -0.6f, -3.0f);
    glTexCoord2f(1.04f, 5.02f); glVertex3f(-0.3f, 1.9f, -8.0f);  /* beyond far */
    glEnd();
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(0.2f, -1.5f, -1.2f);
    glTexCoord2f(2, 0); glVertex3f(1.9f, -1.5f, -1.2f);
    glTexCoord2f(2, 2); glVertex3f(1.9f, 0.3f, -2.5f);
    glTexCoord2f(0, 2); glVertex3f(0.2f, 0.3f, -2.5f);
    glEnd();
    return case_finish();
}
