/* clause: GL 2.1 §5.1 glMapGrid, glEvalMesh1/2 (GL_POINT, GL_LINE, GL_FILL), glEvalPoint1/2; Mesa main/draw.c: glEvalMesh steps u by the du glMapGrid stored (0 before any glMapGrid), glEvalPoint computes i*du+u1; reversed ranges draw nothing; docs/mesa-findings.md "Evaluators" */
#include "feedback_dump.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-2, 2, -2, 2, -10, 10); glMatrixMode(GL_MODELVIEW);
    GLfloat cp[4][3] = {{-1.5f, -1.3f, 0.1f}, {-0.3333333f, 1.7f, -0.7f}, {0.6f, -1.9f, 0.3f}, {1.7f, 1.1f, -0.2f}};
    glMap1f(GL_MAP1_VERTEX_3, 0.1f, 0.9f, 3, 4, &cp[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    fbd_begin(); glEvalMesh1(GL_POINT, 0, 2); fbd_end("default grid: glEvalMesh1 points");
    fbd_begin(); glBegin(GL_POINTS); glEvalPoint1(0); glEvalPoint1(1); glEnd(); fbd_end("default grid: glEvalPoint1");
    glMapGrid1f(7, 0.13f, 0.87f);
    fbd_begin(); glEvalMesh1(GL_POINT, 0, 7); fbd_end("glEvalMesh1 points");
    fbd_begin(); glBegin(GL_POINTS); for (int i = 0; i <= 7; i++) glEvalPoint1(i); glEnd(); fbd_end("glEvalPoint1");
    fbd_begin(); glEvalMesh1(GL_LINE, 2, 5); fbd_end("glEvalMesh1 line 2..5");
    fbd_begin(); glEvalMesh1(GL_LINE, 5, 2); fbd_end("glEvalMesh1 line 5..2");
    fbd_begin(); glEvalMesh1(GL_POINT, -2, 0); fbd_end("glEvalMesh1 points -2..0");
    glMapGrid1d(3, 0.9, 0.1);
    fbd_begin(); glEvalMesh1(GL_LINE, 0, 3); fbd_end("glMapGrid1d reversed");
    GLfloat sp[3][3][3];
    for (int i = 0; i < 3; i++) for (int j = 0; j < 3; j++) { sp[i][j][0] = -1.5f + i * 1.5f; sp[i][j][1] = -1.5f + j * 1.5f; sp[i][j][2] = (i == 1 && j == 1) ? 1.0f : 0.0f; }
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 9, 3, 0, 1, 3, 3, &sp[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    fbd_begin(); glEvalMesh2(GL_POINT, 0, 1, 0, 1); fbd_end("default grid: glEvalMesh2 points");
    glMapGrid2f(3, 0.1f, 0.9f, 2, 0.2f, 0.7f);
    fbd_begin(); glEvalMesh2(GL_FILL, 0, 3, 0, 2); fbd_end("glEvalMesh2 fill");
    fbd_begin(); glEvalMesh2(GL_LINE, 1, 2, 0, 1); fbd_end("glEvalMesh2 line");
    fbd_begin(); glEvalMesh2(GL_POINT, 0, 1, 1, 2); fbd_end("glEvalMesh2 point");
    fbd_begin(); glBegin(GL_POINTS); glEvalPoint2(1, 1); glEvalPoint2(3, 2); glEvalPoint2(-1, 5); glEnd(); fbd_end("glEvalPoint2");
    fbd_begin(); glEvalMesh2(GL_FILL, 0, 3, 2, 2); fbd_end("glEvalMesh2 fill, one row");
    GLfloat gd[4]; GLint gs[2];
    glGetFloatv(GL_MAP1_GRID_DOMAIN, gd); glGetIntegerv(GL_MAP1_GRID_SEGMENTS, gs); printf("grid1 %g %g %d\n", gd[0], gd[1], gs[0]);
    glGetFloatv(GL_MAP2_GRID_DOMAIN, gd); glGetIntegerv(GL_MAP2_GRID_SEGMENTS, gs); printf("grid2 %g %g %g %g %d %d\n", gd[0], gd[1], gd[2], gd[3], gs[0], gs[1]);
    glMapGrid2d(8, 0, 1, 8, 0, 1);
    glColor3f(0, 1, 0); glEvalMesh2(GL_LINE, 0, 8, 0, 8);
    glColor3f(1, 0, 0); glPointSize(3); glEvalMesh2(GL_POINT, 0, 8, 0, 8);
    glDisable(GL_MAP2_VERTEX_3);
    fbd_begin(); glEvalMesh2(GL_FILL, 0, 3, 0, 2); fbd_end("glEvalMesh2 without a vertex map");
    return case_finish();
}
