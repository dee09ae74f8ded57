/* clause: GL 1.5 §2.11.4 glTexGen GL_OBJECT_LINEAR on s and t with planes of object coordinates (a tilted torus-like sphere); /work/probes/texenv-fog/FINDINGS.md §4 (ffvertex_prog.c texgen, model ref_texgen.c) */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-0.6, 0.6, -0.6, 0.6, 1, 10);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    tx_new_random_tex(GL_RGB, 900); tx_filter(GL_NEAREST, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    GLfloat ps[4] = {0.7f, 0.1f, 0.2f, 0.5f}, pt[4] = {-0.1f, 0.9f, 0.3f, 0.4f}; glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR); glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR); glTexGenfv(GL_S, GL_OBJECT_PLANE, ps); glTexGenfv(GL_T, GL_OBJECT_PLANE, pt); glEnable(GL_TEXTURE_GEN_S); glEnable(GL_TEXTURE_GEN_T);
    glTranslatef(0.05f, 0.02f, -3); glRotatef(35, 1, 0.4f, 0.1f);
    GLUquadric *q = gluNewQuadric(); gluSphere(q, 1.1, 18, 12); gluDeleteQuadric(q);
    GLfloat v[4];
    glGetTexGenfv(GL_S, GL_TEXTURE_GEN_MODE, v); printf("s mode 0x%x\n", (int)v[0]);
    glGetTexGenfv(GL_S, GL_OBJECT_PLANE, v); case_print4f("s object plane", v);
    glGetTexGenfv(GL_S, GL_EYE_PLANE, v); case_print4f("s eye plane", v);
    glGetTexGenfv(GL_T, GL_EYE_PLANE, v); case_print4f("t eye plane", v);
    tx_err("end");
    return case_finish();
}
