/* clause: GL 2.1 §2.12 user clip planes: glClipPlane in eye space (through the inverse modelview at the call), smooth-shaded triangles and quads clipped by one, two and three planes, clipped after the frustum planes in index order */
#include "case.h"
static void fan(float cx, float cy, float r) {
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 1); glVertex2f(cx, cy);
    for (int i = 0; i <= 7; i++) {
        float a = i * 6.2831853f / 7;
        glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), (float)(i & 1));
        glVertex2f(cx + r * cosf(a), cy + r * sinf(a));
    }
    glEnd();
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 64);
    case_window_ortho();
    glClear(GL_COLOR_BUFFER_BIT);
    const GLdouble p0[4] = {1, 0.3, 0, -14.2};   /* x + 0.3y >= 14.2 */
    const GLdouble p1[4] = {-0.4, 1, 0, -6.7};
    const GLdouble p2[4] = {0.7, -1, 0, 52.1};
    glClipPlane(GL_CLIP_PLANE0, p0);
    glEnable(GL_CLIP_PLANE0);
    fan(16.3f, 16.4f, 14.7f);
    /* Set under a translation: the plane moves with the modelview at the call. */
    glPushMatrix();
    glTranslatef(32, 0, 0);
    glClipPlane(GL_CLIP_PLANE1, p1);
    glPopMatrix();
    glEnable(GL_CLIP_PLANE1);
    fan(48.2f, 16.6f, 14.9f);
    glDisable(GL_CLIP_PLANE0);
    glClipPlane(GL_CLIP_PLANE3, p2);
    glEnable(GL_CLIP_PLANE3);
    fan(48.4f, 47.1f, 15.2f);
    glDisable(GL_CLIP_PLANE1);
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0); glVertex2f(66.2f, 34.3f);
    glColor3f(0, 1, 0); glVertex2f(93.7f, 33.6f);
    glColor3f(0, 0, 1); glVertex2f(94.1f, 62.8f);
    glColor3f(1, 1, 0); glVertex2f(65.5f, 61.9f);
    glEnd();
    for (int i = 0; i < 4; i++) printf("plane %d enabled %d\n", i, glIsEnabled(GL_CLIP_PLANE0 + i));
    return case_finish();
}
