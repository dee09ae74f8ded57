/* clause: GL 2.1 tables 6.9-6.10 light model and related defaults: ambient (0.2,0.2,0.2,1), local viewer/two side false, single colour, smooth, colour material FRONT_AND_BACK/AMBIENT_AND_DIFFUSE, current colour (1,1,1,1), normal (0,0,1); mesa-behaviour.md §2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLfloat v[4];
    GLint iv[4];
    (void)v;
    (void)iv;
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, v); lc_print("light model ambient", v, 4);
    GLboolean b;
    glGetBooleanv(GL_LIGHT_MODEL_LOCAL_VIEWER, &b); printf("local viewer %d\n", b);
    glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE, &b); printf("two side %d\n", b);
    glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, iv); printf("color control 0x%04x\n", iv[0]);
    glGetIntegerv(GL_SHADE_MODEL, iv); printf("shade model 0x%04x\n", iv[0]);
    glGetIntegerv(GL_COLOR_MATERIAL_FACE, iv); printf("color material face 0x%04x\n", iv[0]);
    glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, iv); printf("color material parameter 0x%04x\n", iv[0]);
    glGetIntegerv(GL_MAX_LIGHTS, iv); printf("max lights %d\n", iv[0]);
    glGetIntegerv(GL_FRONT_FACE, iv); printf("front face 0x%04x\n", iv[0]);
    glGetFloatv(GL_CURRENT_COLOR, v); lc_print("current colour", v, 4);
    glGetFloatv(GL_CURRENT_NORMAL, v); lc_print("current normal", v, 3);
    printf("enabled: lighting %d color_material %d normalize %d rescale_normal %d\n", glIsEnabled(GL_LIGHTING),
           glIsEnabled(GL_COLOR_MATERIAL), glIsEnabled(GL_NORMALIZE), glIsEnabled(GL_RESCALE_NORMAL));
    case_errors("queries");
    /* a lit cell with whatever state the queries left */
    lc_grid(1, 1, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_prepare_identity();
    glLoadIdentity();
    lc_cell(0, 0, 0, 0, -3, 1, 0);
    return case_finish();
}
