/* clause: GL 1.5 §3.9-§3.10 order of the fragment stages: a GL_COMBINE unit (ADD_SIGNED, RGB_SCALE 2), then the separate specular colour, then EXP2 fog, on a lit textured sphere; /work/probes/texenv-fog/FINDINGS.md §2-§3 */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-0.6, 0.6, -0.6, 0.6, 1, 10);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glTranslatef(0, 0, -3.2f); glRotatef(20, 1, 1, 0);
    glEnable(GL_DEPTH_TEST); glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    GLfloat lp[4] = {1, 1, 2, 0}, sp[4] = {1, 1, 1, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, lp); glLightfv(GL_LIGHT0, GL_SPECULAR, sp); glMaterialfv(GL_FRONT, GL_SPECULAR, sp); glMaterialf(GL_FRONT, GL_SHININESS, 30);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    tx_new_random_tex(GL_RGB, 1601);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_ADD_SIGNED); glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE); glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_FOG); glFogi(GL_FOG_MODE, GL_EXP2); glFogf(GL_FOG_DENSITY, 0.3f);
    GLfloat fc[4] = {0.2f, 0.6f, 0.3f, 1}; glFogfv(GL_FOG_COLOR, fc);
    GLUquadric *q = gluNewQuadric(); gluQuadricTexture(q, GL_TRUE); gluSphere(q, 1.2, 16, 12); gluDeleteQuadric(q);
    return case_finish();
}
