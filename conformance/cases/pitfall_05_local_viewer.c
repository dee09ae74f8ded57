/* clause: peers.md §4 pitfall 5 (local-viewer maths); GL 2.1 §2.14.1: with LOCAL_VIEWER the eye vector is -normalize(V_eye); three spheres across the view, each highlight shifted towards the eye; mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 128, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.9, 0.9, -0.45, 0.45, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.1f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.3f, 0.1f, 0.1f, 1);
    lc_mat4(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 2, 2, 1);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    for (int k = -1; k <= 1; k++) {
        glPushMatrix();
        glTranslatef(1.7f * k, 0, -3);
        lc_sphere(0.75f);
        glPopMatrix();
    }
    return case_finish();
}
