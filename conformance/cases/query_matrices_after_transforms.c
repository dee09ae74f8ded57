/* clause: GL 2.1 §2.11.2, §6.1.2 glGetFloatv(GL_MODELVIEW_MATRIX / GL_PROJECTION_MATRIX) after a gluLookAt view and object transforms */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION);
    gluPerspective(50, 1, 0.5, 20);
    case_print_matrix("projection", GL_PROJECTION_MATRIX);
    glMatrixMode(GL_MODELVIEW);
    gluLookAt(2, 3, 6, 0, 0, 0, 0, 1, 0);
    case_print_matrix("view", GL_MODELVIEW_MATRIX);
    glTranslatef(0.5f, -0.25f, 0.1f);
    glRotatef(33, 0.2f, 1, 0.1f);
    glScalef(1.5f, 0.75f, 1);
    case_print_matrix("view*model", GL_MODELVIEW_MATRIX);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    static const float c[6][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}};
    for (int f = 0; f < 6; f++) { /* a unit cube, one flat colour per face */
        int ax = f / 2;
        float s = (f & 1) ? 1 : -1;
        glColor3fv(c[f]);
        glBegin(GL_QUADS);
        for (int k = 0; k < 4; k++) {
            float u = (k == 1 || k == 2) ? 1 : -1, v = (k >= 2) ? 1 : -1;
            float p[3];
            p[ax] = s;
            p[(ax + 1) % 3] = u * s;
            p[(ax + 2) % 3] = v;
            glVertex3fv(p);
        }
        glEnd();
    }
    return case_finish();
}
