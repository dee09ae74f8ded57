/* clause: GL 1.3 §3.8.6/§2.11.4 a mipmapped cube map (LINEAR_MIPMAP_LINEAR) on a lit sphere with GL_REFLECTION_MAP texgen: per-quad LOD from the face coordinates; /work/probes/texture-sampling/FINDINGS.md §6, /work/probes/texenv-fog/FINDINGS.md §4 */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-0.6, 0.6, -0.6, 0.6, 1, 10);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glTranslatef(0, 0, -3);
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_CUBE_MAP, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int f = 0; f < 6; f++)
        for (int l = 0, w = 16; w >= 1; l++, w /= 2) { GLubyte *p = tx_random_rgba(w, w, 1, 161 + f * 10 + l); glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, l, GL_RGBA8, w, w, 0, GL_RGBA, GL_UNSIGNED_BYTE, p); free(p); }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP); glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP); glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glEnable(GL_TEXTURE_GEN_S); glEnable(GL_TEXTURE_GEN_T); glEnable(GL_TEXTURE_GEN_R);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_DEPTH_TEST);
    GLUquadric *q = gluNewQuadric();
    gluSphere(q, 1.0, 16, 12);
    gluDeleteQuadric(q);
    return case_finish();
}
