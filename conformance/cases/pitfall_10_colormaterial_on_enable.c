/* clause: peers.md §4 pitfall 10 (colour material applied only on the next glColor); GL 2.1 §2.14.3: enabling GL_COLOR_MATERIAL copies the current colour at once: no glColor after the glEnable, yet the sphere is green; mesa-behaviour.md §1.4.6 robust order */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_light4(GL_LIGHT0, GL_POSITION, -1, 1, 1, 0);
    glColor4f(0.2f, 0.9f, 0.3f, 1);
    lc_flush_material();
    glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    GLfloat m[4];
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, m);
    lc_print("front diffuse after glEnable", m, 4);
    lc_sphere_at3(1.0f);
    return case_finish();
}
