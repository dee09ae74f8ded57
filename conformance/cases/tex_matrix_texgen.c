/* clause: GL 1.5 §2.11.2/§2.11.4 the texture matrix applies to generated coordinates (OBJECT_LINEAR s,t then a rotating, perspective texture matrix) with LINEAR_MIPMAP_LINEAR on a perspective floor */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    tx_persp_setup();
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    tx_upload_random_mips(16, 16, 960); tx_filter(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE); glEnable(GL_TEXTURE_2D);
    GLfloat ps[4] = {0.5f, 0, 0, 0}, pt[4] = {0, 0, 0.25f, 0};
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR); glTexGenfv(GL_S, GL_OBJECT_PLANE, ps);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR); glTexGenfv(GL_T, GL_OBJECT_PLANE, pt);
    glEnable(GL_TEXTURE_GEN_S); glEnable(GL_TEXTURE_GEN_T);
    glMatrixMode(GL_TEXTURE); glRotatef(25, 0, 0, 1); glTranslatef(0.13f, 0.07f, 0);
    glMatrixMode(GL_MODELVIEW);
    tx_floor(1.0f);
    return case_finish();
}
