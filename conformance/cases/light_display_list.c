/* clause: GL 2.1 §5.4 + §2.14 glLight, glMaterial, glLightModel and glEnable(GL_LIGHTING) compiled into a display list take effect when the list is called; mesa-behaviour.md §2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_sphere_view();
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT1);
    lc_light4(GL_LIGHT1, GL_DIFFUSE, 0.9f, 0.7f, 0.2f, 1);
    lc_light4(GL_LIGHT1, GL_SPECULAR, 1, 1, 1, 1);
    lc_light4(GL_LIGHT1, GL_POSITION, -1, 1, 1, 0);
    lc_mat4(GL_FRONT, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    lc_model4(GL_LIGHT_MODEL_AMBIENT, 0.1f, 0.1f, 0.3f, 1);
    glEndList();
    printf("lighting before glCallList %d\n", glIsEnabled(GL_LIGHTING));
    glCallList(l);
    printf("lighting after glCallList %d\n", glIsEnabled(GL_LIGHTING));
    GLfloat v[4];
    glGetLightfv(GL_LIGHT1, GL_DIFFUSE, v);
    lc_print("light1 diffuse", v, 4);
    lc_sphere_at3(1.0f);
    glDeleteLists(l, 1);
    return case_finish();
}
