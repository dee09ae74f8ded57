/* clause: GL 2.1 §5.1 one-dimensional evaluators: Bézier curves of orders 1..8 and 30, the domain mapping, glEvalCoord1 forms and glMap1d; Mesa math/m_eval.c _math_horner_bezier_curve in f32 (vertices read back through feedback); docs/mesa-findings.md "Evaluators" */
#include "feedback_dump.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-2, 2, -2, 2, -10, 10); glMatrixMode(GL_MODELVIEW);
    static GLfloat cp[30][3];
    for (int i = 0; i < 30; i++) { cp[i][0] = -1.7f + i * 0.113f; cp[i][1] = ((i * 7) % 11) * 0.3f - 1.4f; cp[i][2] = ((i * 5) % 9) * 0.21f - 0.8f; }
    glEnable(GL_MAP1_VERTEX_3);
    int orders[] = {1, 2, 3, 4, 5, 7, 8, 30};
    for (int o = 0; o < 8; o++) {
        glMap1f(GL_MAP1_VERTEX_3, 0.1f, 0.9f, 3, orders[o], &cp[0][0]);
        char tag[32]; sprintf(tag, "order %d", orders[o]);
        fbd_begin();
        glBegin(GL_POINTS);
        for (int i = 0; i <= 6; i++) glEvalCoord1f(0.1f + i * 0.8f / 6);
        glEvalCoord1f(-0.3f); glEvalCoord1f(1.25f);
        glEnd();
        fbd_end(tag);
    }
    /* stride larger than the components, a reversed domain, doubles */
    glMap1f(GL_MAP1_VERTEX_3, 2.0f, -1.0f, 6, 5, &cp[0][0]);
    fbd_begin(); glBegin(GL_POINTS); glEvalCoord1f(1.5f); glEvalCoord1d(0.3); GLfloat uf = -0.4f; glEvalCoord1fv(&uf); GLdouble ud = 0.9; glEvalCoord1dv(&ud); glEnd(); fbd_end("stride 6, domain 2 .. -1");
    static GLdouble dcp[4][3] = {{-1.0000001, 0.3, 0.1}, {0.1234567891, 1.3, 0}, {1, -0.7, 0.2}, {1.5, 1.5, -0.3}};
    glMap1d(GL_MAP1_VERTEX_3, 0.1, 0.7000001, 3, 4, &dcp[0][0]);
    fbd_begin(); glBegin(GL_POINTS); glEvalCoord1d(0.4); glEvalCoord1f(0.55f); glEnd(); fbd_end("glMap1d");
    /* the same curve drawn */
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 8, &cp[0][0]);
    glColor3f(1, 1, 0);
    glBegin(GL_LINE_STRIP); for (int i = 0; i <= 40; i++) glEvalCoord1f(i / 40.0f); glEnd();
    return case_finish();
}
