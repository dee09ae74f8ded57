/* clause: peers.md §4 pitfall 7 (back material ignored in two-sided mode); GL 2.1 §2.14.1: back faces use the back material (emission, ambient, diffuse, specular, shininess) and the negated normal; mesa-behaviour.md §1.3 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.3f, 0.1f, 1);
    lc_mat4(GL_BACK, GL_DIFFUSE, 0.1f, 0.5f, 0.8f, 1);
    lc_mat4(GL_BACK, GL_EMISSION, 0.1f, 0.1f, 0.0f, 1);
    lc_mat4(GL_BACK, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1);
    glMaterialf(GL_BACK, GL_SHININESS, 20.0f);
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 1, 0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    /* the sphere is cut open by drawing only its far half's inside (front faces culled) over its near outside half */
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
    lc_sphere_at3(1.0f);
    glCullFace(GL_BACK);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 64, 24);
    lc_sphere_at3(1.0f);
    glDisable(GL_SCISSOR_TEST);
    return case_finish();
}
