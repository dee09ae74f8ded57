/* clause: GL 2.1 §5.1 GL_MAP1_VERTEX_4 over GL_MAP1_VERTEX_3, GL_MAP1_COLOR_4, GL_MAP2_VERTEX_4 and GL_MAP2_COLOR_4: rational curves and surfaces, the evaluated colour applying to its vertex only; Mesa vbo_exec_eval.c (feedback and image); docs/mesa-findings.md "Evaluators" */
#include "feedback_dump.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-2, 2, -2, 2, -10, 10); glMatrixMode(GL_MODELVIEW);
    GLfloat cp4[3][4] = {{-1, -1, 0, 1}, {0, 2, 0.5f, 2}, {1, -1, 0, 0.5f}};
    GLfloat cp3[2][3] = {{-1, 1, 0}, {1, 1, 0}};
    GLfloat col[3][4] = {{1, 0, 0, 1}, {0, 1, 0, 0.5f}, {0, 0, 1, 0}};
    glMap1f(GL_MAP1_VERTEX_4, 0, 1, 4, 3, &cp4[0][0]);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, &cp3[0][0]);
    glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 3, &col[0][0]);
    glEnable(GL_MAP1_VERTEX_3); glEnable(GL_MAP1_COLOR_4);
    glColor4f(0.2f, 0.3f, 0.4f, 0.5f);
    fbd_begin(); glBegin(GL_POINTS); glEvalCoord1f(0.3f); glVertex2f(0, 0); glEvalCoord1f(0.7f); glEnd(); fbd_end("vertex3 and colour");
    glEnable(GL_MAP1_VERTEX_4);
    fbd_begin(); glBegin(GL_POINTS); glEvalCoord1f(0.3f); glVertex2f(0, 0); glEvalCoord1f(0.7f); glEnd(); fbd_end("vertex4 (over vertex3) and colour");
    GLfloat c[4]; glGetFloatv(GL_CURRENT_COLOR, c); printf("current colour %g %g %g %g\n", c[0], c[1], c[2], c[3]);
    glDisable(GL_MAP1_COLOR_4);
    GLfloat sp[3][2][4];
    for (int i = 0; i < 3; i++) for (int j = 0; j < 2; j++) { sp[i][j][0] = -1.6f + i * 1.4f; sp[i][j][1] = -1.5f + j * 2.8f + i * 0.2f; sp[i][j][2] = 0.1f * i; sp[i][j][3] = 1 + 0.5f * ((i + j) % 2); }
    GLfloat sc[2][2][4] = {{{1, 0, 0, 1}, {0, 1, 0, 1}}, {{0, 0, 1, 1}, {1, 1, 1, 1}}};
    glMap2f(GL_MAP2_VERTEX_4, 0, 1, 8, 3, 0, 1, 4, 2, &sp[0][0][0]);
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 8, 2, 0, 1, 4, 2, &sc[0][0][0]);
    glEnable(GL_MAP2_VERTEX_4); glEnable(GL_MAP2_COLOR_4);
    fbd_begin(); glBegin(GL_POINTS); glEvalCoord2f(0.25f, 0.75f); glEvalCoord2f(0.6f, 0.1f); glEnd(); fbd_end("surface vertex4 and colour");
    glMapGrid2f(12, 0, 1, 12, 0, 1);
    glShadeModel(GL_SMOOTH);
    glEvalMesh2(GL_FILL, 0, 12, 0, 12);
    glColor3f(1, 1, 1);
    glEvalMesh1(GL_LINE, 0, 0);
    glMapGrid1f(20, 0, 1);
    glEvalMesh1(GL_LINE, 0, 20);
    return case_finish();
}
