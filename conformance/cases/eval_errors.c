/* clause: GL 2.1 §5.1 evaluator errors: glMap1/glMap2 (u1 == u2, orders outside 1..GL_MAX_EVAL_ORDER, a NULL pointer, targets, strides, in Mesa's order), glMapGrid, glEvalMesh modes, glGetMap; inside glBegin/glEnd; Mesa main/eval.c and draw.c; docs/mesa-findings.md "Evaluators" */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    GLfloat p[64] = {0};
    GLint meo; glGetIntegerv(GL_MAX_EVAL_ORDER, &meo); printf("GL_MAX_EVAL_ORDER %d\n", meo);
    glMap1f(GL_MAP1_VERTEX_3, 1, 1, 3, 4, p); case_errors("glMap1f u1 == u2");
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 0, p); case_errors("glMap1f order 0");
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 31, p); case_errors("glMap1f order 31");
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, NULL); case_errors("glMap1f NULL");
    glMap1f(0x1234, 0, 1, 3, 4, p); case_errors("glMap1f bad target");
    glMap1f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, p); case_errors("glMap1f MAP2 target");
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 4, p); case_errors("glMap1f stride 2");
    glMap1f(0x1234, 1, 1, 2, 0, NULL); case_errors("glMap1f all wrong");
    glMap1f(0x1234, 0, 1, 2, 4, p); case_errors("glMap1f bad target and stride");
    glMap1d(GL_MAP1_TEXTURE_COORD_4, 0, 1, 3, 2, (GLdouble *)p); case_errors("glMap1d texcoord4 stride 3");
    glMap1d(GL_MAP1_INDEX, 0.5, 0.5, 1, 2, (GLdouble *)p); case_errors("glMap1d u1 == u2");
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 1, 1, 3, 2, p); case_errors("glMap2f v1 == v2");
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 3, 31, p); case_errors("glMap2f vorder 31");
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, -1, 0, 1, 3, 2, p); case_errors("glMap2f uorder -1");
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 2, 2, 0, 1, 3, 2, p); case_errors("glMap2f ustride 2");
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 2, 2, p); case_errors("glMap2f vstride 2");
    glMap2f(GL_MAP1_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, p); case_errors("glMap2f MAP1 target");
    glMap2d(GL_MAP2_COLOR_4, 0, 1, 4, 2, 0, 1, 4, 2, NULL); case_errors("glMap2d NULL");
    glMapGrid1f(0, 0, 1); case_errors("glMapGrid1f(0)");
    glMapGrid1d(-3, 0, 1); case_errors("glMapGrid1d(-3)");
    glMapGrid2f(1, 0, 1, 0, 0, 1); case_errors("glMapGrid2f(1, .., 0, ..)");
    glMapGrid2d(0, 0, 1, 1, 0, 1); case_errors("glMapGrid2d(0, .., 1, ..)");
    glMapGrid1f(4, 1, 1); case_errors("glMapGrid1f(4, 1, 1)");
    glEvalMesh1(GL_FILL, 0, 1); case_errors("glEvalMesh1(GL_FILL)");
    glEvalMesh2(GL_POLYGON, 0, 1, 0, 1); case_errors("glEvalMesh2(GL_POLYGON)");
    glEvalMesh1(0x1234, 0, 1); case_errors("glEvalMesh1(bad) with the vertex maps off");
    GLfloat g9[4] = {9, 9, 9, 9}; GLint i9[4] = {9, 9, 9, 9}; GLdouble d9[4] = {9, 9, 9, 9};
    glGetMapfv(0x1234, GL_COEFF, g9); case_errors("glGetMapfv(bad target)");
    glGetMapiv(GL_MAP1_VERTEX_3, 0x1234, i9); case_errors("glGetMapiv(bad query)");
    glGetMapdv(0x1234, 0x1234, d9); case_errors("glGetMapdv(bad, bad)");
    glGetMapfv(GL_MAP2_NORMAL, GL_ORDER + 3, g9); case_errors("glGetMapfv(GL_ORDER + 3)");
    printf("outputs unchanged: %d %d %d\n", g9[0] == 9, i9[0] == 9, d9[0] == 9);
    glBegin(GL_POINTS); glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, p); glEnd(); case_errors("glMap1f inside glBegin/glEnd");
    glBegin(GL_POINTS); glMapGrid1f(2, 0, 1); glEnd(); case_errors("glMapGrid1f inside glBegin/glEnd");
    glBegin(GL_POINTS); glEvalMesh1(GL_POINT, 0, 1); glEnd(); case_errors("glEvalMesh1 inside glBegin/glEnd");
    glBegin(GL_POINTS); glGetMapfv(GL_MAP1_VERTEX_3, GL_ORDER, g9); glEnd(); case_errors("glGetMapfv inside glBegin/glEnd");
    glBegin(GL_POINTS); glEvalCoord1f(0.5f); glEvalCoord2f(0.5f, 0.5f); glEvalPoint1(1); glEvalPoint2(1, 1); glEnd(); case_errors("glEvalCoord/glEvalPoint inside glBegin/glEnd");
    glEvalCoord1f(0.5f); glEvalPoint2(0, 0); case_errors("glEvalCoord/glEvalPoint outside glBegin/glEnd");
    GLint ord; glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, &ord); printf("map1 vertex3 order after the failed calls %d\n", ord);
    GLfloat gd[2]; GLint gs; glGetFloatv(GL_MAP1_GRID_DOMAIN, gd); glGetIntegerv(GL_MAP1_GRID_SEGMENTS, &gs); printf("grid1 %g %g %d\n", gd[0], gd[1], gs);
    return case_finish();
}
