/* clause: GLU 1.3 §4.1 gluPickMatrix picking, GL 2.1 §5.2: a row of cubes under a perspective camera picked at several cursor positions and box sizes; which names hit and their depths as Mesa reports them; docs/mesa-findings.md "Pixel path" §11 */
#include "pixel.h"
static void cube(void) {
    static const float n[6][3] = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; f++) {
        float a[3] = {n[f][1], n[f][2], n[f][0]}, b[3] = {n[f][2], n[f][0], n[f][1]};
        for (int k = 0; k < 4; k++) {
            float s = (k == 0 || k == 3) ? -0.5f : 0.5f, t = k < 2 ? -0.5f : 0.5f;
            glVertex3f(n[f][0] * 0.5f + s * a[0] + t * b[0], n[f][1] * 0.5f + s * a[1] + t * b[1], n[f][2] * 0.5f + s * a[2] + t * b[2]);
        }
    }
    glEnd();
}
static void scene(void) {
    for (int k = 0; k < 5; k++) {
        glLoadName(100 + k);
        glPushMatrix(); glTranslatef(-3 + 1.5f * k, -1 + 0.4f * k, -6 - k); glRotatef(25.0f * k, 0.3f, 1, 0.2f); cube(); glPopMatrix();
    }
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 48);
    GLint vp[4] = {0, 0, 64, 48};
    glViewport(0, 0, 64, 48);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    float picks[][4] = {{32, 24, 3, 3}, {16, 17, 30, 10}, {5, 5, 2, 2}, {47.5f, 30.25f, 4, 4}, {32, 24, 64, 48}, {60, 2, 1, 1}, {23, 20, 0.5f, 0.5f}};
    for (int p = 0; p < 7; p++) {
        px_select(); glPushName(0);
        glMatrixMode(GL_PROJECTION); glLoadIdentity();
        gluPickMatrix(picks[p][0], picks[p][1], picks[p][2], picks[p][3], vp);
        gluPerspective(45, 64.0 / 48, 1, 20);
        glMatrixMode(GL_MODELVIEW);
        scene();
        char b[64]; snprintf(b, sizeof b, "pick (%g,%g) %gx%g", picks[p][0], picks[p][1], picks[p][2], picks[p][3]);
        px_sel_dump(b, glRenderMode(GL_RENDER));
    }
    /* the same scene rendered, for the image */
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPerspective(45, 64.0 / 48, 1, 20); glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST); glClearColor(0, 0, 0, 1); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int k = 0; k < 5; k++) { glColor3f(0.2f * k, 1 - 0.2f * k, 0.5f); glPushMatrix(); glTranslatef(-3 + 1.5f * k, -1 + 0.4f * k, -6 - k); glRotatef(25.0f * k, 0.3f, 1, 0.2f); cube(); glPopMatrix(); }
    return case_finish();
}
