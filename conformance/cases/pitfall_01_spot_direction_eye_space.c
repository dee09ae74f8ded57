/* clause: peers.md §4 pitfall 1 (spot direction not transformed to eye space); GL 2.1 §2.14.1: the spot direction is multiplied by the upper 3×3 of the modelview at glLight time; mesa-behaviour.md §2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.9f, 0.7f, 1);
    lc_mat4(GL_FRONT, GL_AMBIENT, 0.3f, 0.3f, 0.5f, 1);
    lc_light4(GL_LIGHT0, GL_AMBIENT, 0.3f, 0.3f, 0.3f, 1);
    lc_model4(GL_LIGHT_MODEL_AMBIENT, 0.2f, 0.2f, 0.2f, 1);
    /* view: the whole scene is rotated 25° about y; the spot sits at world (0,0,2) aiming at the sphere at the
     * world origin along world -z. Untransformed, the direction would miss the sphere. */
    glTranslatef(0, 0, -3);
    glRotatef(25, 0, 1, 0);
    lc_light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.2f, 2.5f, 1);
    lc_light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0, 0, -1, 0);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 12.0f);
    GLfloat d[4];
    glGetLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
    lc_print("eye-space spot direction", d, 3);
    lc_sphere(1.0f);
    return case_finish();
}
