/* clause: GL 2.1 §5.1 two-dimensional evaluators and GL_AUTO_NORMAL: Horner surfaces and de Casteljau points with normalized cross-product normals for orders 2..6 (vertex 3 and 4), lit; Mesa math/m_eval.c and vbo_exec_eval.c (feedback); docs/mesa-findings.md "Evaluators" */
#include "feedback_dump.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-2, 2, -2, 2, -10, 10); glMatrixMode(GL_MODELVIEW);
    static GLfloat net[8][8][4];
    for (int i = 0; i < 8; i++) for (int j = 0; j < 8; j++) {
        net[i][j][0] = i * 0.4f - 1.3f + j * 0.05f; net[i][j][1] = j * 0.3f - 1.1f - i * 0.02f;
        net[i][j][2] = ((i * 5 + j * 11) % 7) * 0.2f - 0.5f; net[i][j][3] = 1.0f + ((i + 2 * j) % 3) * 0.25f;
    }
    /* Three lights along the axes with red, green and blue diffuse colours and nothing else:
     * the lit colour is the normal's positive part, read back exactly; the second half of
     * each test flips the lights for the negative part. */
    GLfloat zero[4] = {0, 0, 0, 1}, white[4] = {1, 1, 1, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, zero); glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, white);
    glEnable(GL_LIGHTING);
    for (int l = 0; l < 3; l++) {
        GLfloat d[4] = {l == 0, l == 1, l == 2, 1};
        glLightfv(GL_LIGHT0 + l, GL_DIFFUSE, d); glLightfv(GL_LIGHT0 + l, GL_SPECULAR, zero); glEnable(GL_LIGHT0 + l);
    }
    int ords[][2] = {{2, 2}, {2, 5}, {5, 2}, {3, 3}, {6, 4}, {4, 6}, {2, 3}, {3, 2}};
    for (int pass = 0; pass < 4; pass++) {
        GLenum target = pass & 1 ? GL_MAP2_VERTEX_4 : GL_MAP2_VERTEX_3;
        glDisable(GL_MAP2_VERTEX_3); glDisable(GL_MAP2_VERTEX_4); glEnable(target);
        if (pass & 2) glEnable(GL_AUTO_NORMAL); else glDisable(GL_AUTO_NORMAL);
        glNormal3f(0.2f, 0.1f, 0.9f);
        for (int o = 0; o < 8; o++) {
            glMap2f(target, 0, 1, 32, ords[o][0], 0, 1, 4, ords[o][1], &net[0][0][0]);
            char tag[64]; sprintf(tag, "%s %s %dx%d", pass & 1 ? "vertex4" : "vertex3", pass & 2 ? "auto normal" : "horner", ords[o][0], ords[o][1]);
            for (int sign = 1; sign >= -1; sign -= 2) {
                for (int l = 0; l < 3; l++) {
                    GLfloat lp[4] = {sign * (l == 0), sign * (l == 1), sign * (l == 2), 0};
                    glLightfv(GL_LIGHT0 + l, GL_POSITION, lp);
                }
                fbd_begin(); glBegin(GL_POINTS); glEvalCoord2f(0.3f, 0.6f); glEvalCoord2f(0.85f, 0.15f); glEvalCoord2f(0, 1); glEnd(); fbd_end(tag);
            }
        }
    }
    /* a map with the domain not [0, 1] */
    glMap2f(GL_MAP2_VERTEX_3, 0.2f, 1.2f, 32, 4, -0.5f, 0.5f, 4, 3, &net[0][0][0]);
    glDisable(GL_MAP2_VERTEX_4); glEnable(GL_MAP2_VERTEX_3); glEnable(GL_AUTO_NORMAL);
    fbd_begin(); glBegin(GL_POINTS); glEvalCoord2f(0.45f, -0.2f); glEvalCoord2d(1.0, 0.3); GLfloat uv[2] = {0.7f, 0}; glEvalCoord2fv(uv); GLdouble duv[2] = {1.1, 0.45}; glEvalCoord2dv(duv); glEnd(); fbd_end("4x3 on [0.2, 1.2] x [-0.5, 0.5]");
    for (int l = 0; l < 3; l++) { GLfloat lp[4] = {0.3f * (l + 1), 0.5f, 1, 0}; glLightfv(GL_LIGHT0 + l, GL_POSITION, lp); }
    glMapGrid2f(16, 0.2f, 1.2f, 16, -0.5f, 0.5f);
    glEvalMesh2(GL_FILL, 0, 16, 0, 16);
    return case_finish();
}
