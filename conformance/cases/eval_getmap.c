/* clause: GL 2.1 §6.1.10 glGetMap (GL_COEFF, GL_ORDER, GL_DOMAIN) for all 18 targets: the initial maps, values set by glMap1f/glMap1d/glMap2f, glGetMapiv rounding (lroundf, truncated to GLint), doubles converted to float; evaluator enables through glIsEnabled/glGet; Mesa main/eval.c; docs/mesa-findings.md "Evaluators" */
#include "case.h"
static void getmap(GLenum target) {
    GLfloat f[256]; GLdouble d[256]; GLint iv[256];
    GLint ord[2] = {0, 0}; glGetMapiv(target, GL_ORDER, ord);
    int two = target >= GL_MAP2_COLOR_4;
    int comps[9] = {4, 1, 3, 1, 2, 3, 4, 3, 4};
    int n = comps[target & 0xF] * ord[0] * (two ? ord[1] : 1);
    glGetMapfv(target, GL_COEFF, f); glGetMapdv(target, GL_COEFF, d); glGetMapiv(target, GL_COEFF, iv);
    printf("0x%04x order %d %d:", target, ord[0], two ? ord[1] : 0);
    for (int i = 0; i < n && i < 24; i++) printf(" %.9g/%.17g/%d", f[i], d[i], iv[i]);
    GLfloat dom[4]; GLint idom[4]; GLdouble ddom[4];
    glGetMapfv(target, GL_DOMAIN, dom); glGetMapiv(target, GL_DOMAIN, idom); glGetMapdv(target, GL_DOMAIN, ddom);
    printf(" | domain %g %g", dom[0], dom[1]); if (two) printf(" %g %g", dom[2], dom[3]);
    printf(" / %d %d", idom[0], idom[1]); if (two) printf(" %d %d", idom[2], idom[3]);
    printf(" / %.17g %.17g\n", ddom[0], ddom[1]);
    GLfloat ordf[2]; GLdouble ordd[2]; glGetMapfv(target, GL_ORDER, ordf); glGetMapdv(target, GL_ORDER, ordd);
    printf("   order as float %g, double %g\n", ordf[0], ordd[0]);
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    for (GLenum t = GL_MAP1_COLOR_4; t <= GL_MAP1_VERTEX_4; t++) { getmap(t); getmap(t + 0x20); }
    for (GLenum t = GL_MAP1_COLOR_4; t <= GL_MAP1_VERTEX_4; t++) { GLboolean b = 9; glGetBooleanv(t, &b); printf("0x%04x enabled %d %d | 0x%04x %d\n", t, glIsEnabled(t), b, t + 0x20, glIsEnabled(t + 0x20)); }
    printf("auto normal %d\n", glIsEnabled(GL_AUTO_NORMAL));
    glEnable(GL_MAP1_INDEX); glEnable(GL_MAP2_TEXTURE_COORD_3); glEnable(GL_AUTO_NORMAL);
    GLboolean b; glGetBooleanv(GL_MAP2_TEXTURE_COORD_3, &b);
    printf("after glEnable: map1 index %d map2 texcoord3 %d (%d) auto normal %d\n", glIsEnabled(GL_MAP1_INDEX), glIsEnabled(GL_MAP2_TEXTURE_COORD_3), b, glIsEnabled(GL_AUTO_NORMAL));
    GLfloat r5[4][3] = {{0.5f, 1.5f, -0.5f}, {2.5f, -1.5f, 2.4999f}, {1e10f, -1e10f, 0.49999997f}, {3, 4, 5}};
    glMap1f(GL_MAP1_VERTEX_3, -0.5f, 2.5f, 3, 4, &r5[0][0]); getmap(GL_MAP1_VERTEX_3);
    GLdouble dcp[3][3] = {{-1.0000001, 0.3, 0.1}, {0.1234567891, 1.3, 0}, {1, -0.7, 0.2}};
    glMap1d(GL_MAP1_NORMAL, 0.1, 0.7000001, 3, 3, &dcp[0][0]); getmap(GL_MAP1_NORMAL);
    GLfloat tex[2][2][2] = {{{0, 0}, {1, 0}}, {{0, 1}, {1, 1}}};
    glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 1, 2, 2, 0, 1, 4, 2, &tex[0][0][0]); getmap(GL_MAP2_TEXTURE_COORD_2);
    GLfloat idx[3] = {1.5f, 2.5f, -7.25f};
    glMap2f(GL_MAP2_INDEX, -3.5f, 0.5f, 1, 1, 1.5f, 9, 1, 3, idx); getmap(GL_MAP2_INDEX);
    GLfloat col[5][6];
    for (int i = 0; i < 5; i++) for (int j = 0; j < 6; j++) col[i][j] = i * 0.25f + j * 0.125f - 0.3f;
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 6, 5, 2, 3, 1, 2, &col[0][0]); getmap(GL_MAP2_COLOR_4);
    case_errors("end");
    return case_finish();
}
