/* clause: peers.md §4 pitfall 8 (rescale-normal treated as normalize); GL 2.1 §2.11.3: RESCALE_NORMAL only undoes the modelview's uniform scale, so input normals of length 2 stay length 2 (left) while NORMALIZE makes them unit (right); mesa-behaviour.md §1.1 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 128, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.4f, 0.3f, 0.2f, 1);
    lc_mat4(GL_FRONT, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 8.0f);
    lc_light4(GL_LIGHT0, GL_POSITION, -1, 1, 1, 0);
    for (int k = 0; k < 2; k++) {
        glViewport(64 * k, 0, 64, 64);
        if (k == 0) { glEnable(GL_RESCALE_NORMAL); glDisable(GL_NORMALIZE); }
        else { glDisable(GL_RESCALE_NORMAL); glEnable(GL_NORMALIZE); }
        glPushMatrix();
        glTranslatef(0, 0, -3);
        glScalef(0.5f, 0.5f, 0.5f);
        lc_sphere_ns(2.0f, 2.0f);
        glPopMatrix();
    }
    return case_finish();
}
