/* clause: GL 1.2 §3.9 GL_SEPARATE_SPECULAR_COLOR: the specular colour is added after texturing (MODULATE with a dark texture keeps bright highlights); GL_SINGLE_COLOR modulates them; lit sphere in two viewports; /work/probes/texenv-fog/FINDINGS.md §2 (colour sum) */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 48);
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_DEPTH_TEST);
    GLfloat lp[4] = {1, 1.5f, 2, 0}, spec[4] = {1, 1, 1, 1}, ms[4] = {0.9f, 0.8f, 0.7f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, lp); glLightfv(GL_LIGHT0, GL_SPECULAR, spec);
    glMaterialfv(GL_FRONT, GL_SPECULAR, ms); glMaterialf(GL_FRONT, GL_SHININESS, 20);
    GLubyte a[4] = {60, 30, 90, 255}, b[4] = {200, 180, 40, 255};
    GLubyte *p = tx_checker(8, 8, 2, a, b);
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, p); free(p);
    tx_filter(GL_LINEAR, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    GLUquadric *q = gluNewQuadric(); gluQuadricTexture(q, GL_TRUE);
    for (int i = 0; i < 2; i++) {
        glViewport(48 * i, 0, 48, 48);
        glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-0.6, 0.6, -0.6, 0.6, 1, 10);
        glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glTranslatef(0, 0, -3); glRotatef(30, 1, 0.3f, 0);
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, i ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
        gluSphere(q, 1.0, 14, 10);
    }
    gluDeleteQuadric(q);
    GLint cc; glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &cc); printf("color control 0x%x\n", cc);
    return case_finish();
}
