/* clause: peers.md §4 pitfall 4 (half-vector sign for the infinite viewer); GL 2.1 §2.14.1: h = normalize(normalize(P) + (0,0,1)), the highlight lies half-way between the light and the view direction; mesa-behaviour.md §2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.1f, 0.2f, 0.4f, 1);
    lc_mat4(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    lc_light4(GL_LIGHT0, GL_POSITION, 1, 0.2f, 0.4f, 0); /* light from the right: highlight at about 34° right of centre */
    lc_sphere_at3(1.0f);
    return case_finish();
}
