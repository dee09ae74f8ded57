/* clause: GL 2.1 §2.14.1 LOCAL_VIEWER and TWO_SIDE are booleans, param != 0 (0.5 and -1 are true, 0 false); mesa-behaviour.md §2 */
#include "light_common.h"
#include <limits.h>
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    GLfloat v[4];
    GLint iv[4];
    (void)v;
    (void)iv;
    GLboolean b;
    static const float vals[4] = {0.5f, -1.0f, 0.0f, 3.0f};
    for (int i = 0; i < 4; i++) {
        glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, vals[i]);
        glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE, &b);
        printf("two side %.1f -> %d\n", vals[i], b);
        glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, vals[i]);
        glGetBooleanv(GL_LIGHT_MODEL_LOCAL_VIEWER, &b);
        printf("local viewer %.1f -> %d\n", vals[i], b);
    }
    GLfloat one = 1.0f;
    glLightModelfv(GL_LIGHT_MODEL_TWO_SIDE, &one);
    glGetFloatv(GL_LIGHT_MODEL_TWO_SIDE, v); lc_print("two side as float", v, 1);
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
