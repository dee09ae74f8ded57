/* clause: GL 2.1 §3.5.5 polygon offset: the wireframe-over-solid idiom (filled pass with GL_POLYGON_OFFSET_FILL, then GL_LINE pass with GL_LEQUAL) on a perspective mesh, and without the offset (z-fighting) */
#include "case.h"
static void mesh(void) {
    for (int j = 0; j < 4; j++) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= 4; i++) {
            float x = -1 + i * 0.5f, y0 = -1 + j * 0.5f, y1 = y0 + 0.5f;
            glVertex3f(x, y0, 0.3f * sinf(x * 2 + y0));
            glVertex3f(x, y1, 0.3f * sinf(x * 2 + y1));
        }
        glEnd();
    }
}
static void scene(float dx, int offset) {
    glPushMatrix();
    glTranslatef(dx, 0, -4);
    glRotatef(-50, 1, 0, 0);
    glRotatef(20, 0, 0, 1);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    if (offset) glEnable(GL_POLYGON_OFFSET_FILL);
    glColor3f(0.2f, 0.3f, 0.8f);
    mesh();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(1, 1, 0.3f);
    mesh();
    glPopMatrix();
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 128, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -0.5, 0.5, 2, 8);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPolygonOffset(1, 1);
    scene(-1.9f, 1);
    scene(1.9f, 0);
    return case_finish();
}
