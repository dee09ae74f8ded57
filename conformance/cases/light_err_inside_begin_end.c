/* clause: GL 2.1 §2.6.3 glLight, glLightModel, glShadeModel, glEnable inside glBegin/glEnd give GL_INVALID_OPERATION (reported after glEnd); glMaterial is legal there; mesa-behaviour.md §2 errors */
#include "light_common.h"
#define TRY(call) do { call; case_errors(#call); } while (0)
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLfloat v[4] = {0.5f, 0.5f, 0.5f, 1};
    GLint iv[4] = {0, 0, 0, 0};
    (void)v;
    (void)iv;
    printf("start\n");
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glBegin(GL_TRIANGLES);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, v);
    glEnd();
    case_errors("glLightfv inside Begin/End");
    glBegin(GL_TRIANGLES);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glEnd();
    case_errors("glLightModeli inside Begin/End");
    glBegin(GL_TRIANGLES);
    glShadeModel(GL_FLAT);
    glEnd();
    case_errors("glShadeModel inside Begin/End");
    glBegin(GL_TRIANGLES);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnd();
    case_errors("glColorMaterial inside Begin/End");
    glBegin(GL_TRIANGLES);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    glEnd();
    case_errors("glMaterialfv inside Begin/End");
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v); lc_print("front diffuse", v, 4);
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, v); lc_print("light0 diffuse (unchanged)", v, 4);
    glGetIntegerv(GL_SHADE_MODEL, iv); printf("shade model 0x%04x\n", iv[0]);
    glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, iv); printf("color material parameter 0x%04x\n", iv[0]);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    lc_grid(1, 1, 16);
    glBegin(GL_TRIANGLES);
    glEnable(GL_LIGHTING);
    glEnd();
    case_errors("glEnable inside Begin/End");
    printf("lighting %d\n", glIsEnabled(GL_LIGHTING));
    printf("end\n");
    /* a lit cell with whatever state survived */
    lc_grid(1, 1, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    lc_cell(0, 0, 0, 0, -3, 1, 0);
    return case_finish();
}
