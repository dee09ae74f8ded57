/* clause: GL 2.1 §4.2.4 the classic accumulation-buffer motion blur and antialiasing loops (redbook accpersp/accanti style): a lit scene drawn with jittered projections, each ACCUMulated 1/n, then RETURN; docs/mesa-findings.md "Pixel path" §8 */
#include "pixel.h"
int main(int argc, char **argv) {
    px_begin_accum(argc, argv, 64, 64, 16);
    glEnable(GL_DEPTH_TEST); glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_NORMALIZE);
    GLfloat lp[4] = {1, 2, 3, 0}; glLightfv(GL_LIGHT0, GL_POSITION, lp);
    static const float jit[8][2] = {{-0.334f, 0.334f}, {0.334f, -0.334f}, {-0.121f, -0.364f}, {0.364f, 0.121f}, {0.121f, 0.364f}, {-0.364f, -0.121f}, {0.0f, 0.0f}, {0.25f, -0.25f}};
    glClearAccum(0, 0, 0, 0); glClear(GL_ACCUM_BUFFER_BIT);
    for (int j = 0; j < 8; j++) {
        glClearColor(0.1f, 0.1f, 0.2f, 1); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glMatrixMode(GL_PROJECTION); glLoadIdentity();
        glTranslatef(jit[j][0] * 2 / 64, jit[j][1] * 2 / 64, 0); gluPerspective(45, 1, 1, 20);
        glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glTranslatef(0.15f * j, 0, -6); glRotatef(30 + 4 * j, 1, 1, 0);
        GLfloat d[4] = {0.8f, 0.3f, 0.2f, 1}; glMaterialfv(GL_FRONT, GL_DIFFUSE, d);
        glBegin(GL_QUADS);
        for (int f = 0; f < 6; f++) {
            static const float n[6][3] = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
            glNormal3fv(n[f]);
            float a[3] = {n[f][1], n[f][2], n[f][0]}, b[3] = {n[f][2], n[f][0], n[f][1]};
            for (int k = 0; k < 4; k++) {
                float s = (k == 0 || k == 3) ? -1 : 1, t = k < 2 ? -1 : 1;
                glVertex3f(n[f][0] + s * a[0] + t * b[0], n[f][1] + s * a[1] + t * b[1], n[f][2] + s * a[2] + t * b[2]);
            }
        }
        glEnd();
        glAccum(GL_ACCUM, 1.0f / 8);
    }
    glAccum(GL_RETURN, 1);
    px_hash("blurred image", GL_RGBA, 0, 0, 64, 64);
    return case_finish();
}
