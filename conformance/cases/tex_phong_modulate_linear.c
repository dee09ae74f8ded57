/* clause: GL_WIN_phong_shading with texturing: a lit sphere with a LINEAR RGB texture, GL_SINGLE_COLOR (issue 22 §6: lit per pixel, then textured, then the separate specular colour); reference: tex_phong.h's GLSL program on Mesa */
#include "tex_phong.h"
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    phong_view();
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    GLfloat lp[4] = {1.5f, 2.0f, 3.0f, 1.0f}, sp[4] = {1, 1, 1, 1}, ms[4] = {0.8f, 0.8f, 0.7f, 1}, md[4] = {0.9f, 0.85f, 0.8f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, lp); glLightfv(GL_LIGHT0, GL_SPECULAR, sp);
    glMaterialfv(GL_FRONT, GL_SPECULAR, ms); glMaterialfv(GL_FRONT, GL_DIFFUSE, md); glMaterialf(GL_FRONT, GL_SHININESS, 24);
    tx_new_random_tex(GL_RGB, 3201);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glRotatef(25, 1, 0.2f, 0);
    tex_phong_on();
    tex_phong_sphere(1.6f, 20, 14, 2.0f);
    phong_off();
    return case_finish();
}
