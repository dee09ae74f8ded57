/* clause: GL 2.1 §6.1.14 glPushAttrib(GL_LIGHTING_BIT)/glPopAttrib saves and restores lights, materials, light model, shade model and GL_LIGHTING; mesa-behaviour.md §2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    lc_grid(2, 1, 32);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.2f, 0.5f, 0.9f, 1);
    lc_light4(GL_LIGHT0, GL_POSITION, 0.3f, 0.2f, 1, 0);
    glPushAttrib(GL_LIGHTING_BIT);
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.2f, 0.1f, 1);
    lc_light4(GL_LIGHT0, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1);
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 1, 0);
    lc_model4(GL_LIGHT_MODEL_AMBIENT, 0.5f, 0, 0, 1);
    glEnable(GL_LIGHT1);
    glShadeModel(GL_SMOOTH);
    glNormal3f(0, 0, 1);
    lc_cell(0, 0, 0, 0, -3, 1, 0); /* left: the changed state (smooth, but all vertices share the normal) */
    glPopAttrib();
    GLfloat v[4];
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v); lc_print("front diffuse", v, 4);
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, v); lc_print("light0 diffuse", v, 4);
    glGetLightfv(GL_LIGHT0, GL_POSITION, v); lc_print("light0 position", v, 4);
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, v); lc_print("model ambient", v, 4);
    GLint sm;
    glGetIntegerv(GL_SHADE_MODEL, &sm);
    printf("light1 %d lighting %d shade model 0x%04x\n", glIsEnabled(GL_LIGHT1), glIsEnabled(GL_LIGHTING), sm);
    lc_cell(1, 0, 0, 0, -3, 1, 0); /* right: the restored state */
    return case_finish();
}
