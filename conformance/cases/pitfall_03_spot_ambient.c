/* clause: peers.md §4 pitfall 3 (spot factor not applied to ambient); GL 2.1 §2.14.1: att·spot multiplies ambient + diffuse + specular: the light's ambient shows only inside the cone, also on surfaces facing away; mesa-behaviour.md §1.2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_AMBIENT, 1, 1, 1, 1);
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.3f, 0.1f, 0.1f, 1);
    lc_light4(GL_LIGHT0, GL_AMBIENT, 0.2f, 0.6f, 0.9f, 1);
    /* spot from behind the sphere, pointing at the viewer: only the ambient reaches the visible side */
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, -6, 1);
    lc_light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0, 0, 1, 0);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 12.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 1.0f);
    lc_sphere_at3(1.0f);
    return case_finish();
}
