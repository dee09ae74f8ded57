/* clause: GL 2.1 §2.14.3 glColorMaterial(GL_FRONT_AND_BACK, GL_SPECULAR): the current colour replaces the material specular on both faces (back faces in rows 2-3 track too); mesa-behaviour.md §1.5, §1.4.6 robust order */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_grid(4, 4, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    lc_model4(GL_LIGHT_MODEL_AMBIENT, 0.2f, 0.2f, 0.2f, 1);
    lc_light4(GL_LIGHT0, GL_AMBIENT, 0.3f, 0.3f, 0.3f, 1);
    lc_light4(GL_LIGHT0, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1);
    lc_light4(GL_LIGHT0, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
    lc_light4(GL_LIGHT0, GL_POSITION, 0, 0, 1, 0);
    /* untracked material: front and back differ so that the tracked face is visible */
    lc_mat4(GL_FRONT, GL_EMISSION, 0.05f, 0.0f, 0.0f, 1);
    lc_mat4(GL_FRONT, GL_AMBIENT, 0.2f, 0.1f, 0.1f, 1);
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.4f, 0.3f, 0.3f, 1);
    lc_mat4(GL_FRONT, GL_SPECULAR, 0.3f, 0.3f, 0.2f, 1);
    lc_mat4(GL_BACK, GL_EMISSION, 0.0f, 0.0f, 0.05f, 1);
    lc_mat4(GL_BACK, GL_AMBIENT, 0.1f, 0.1f, 0.2f, 1);
    lc_mat4(GL_BACK, GL_DIFFUSE, 0.3f, 0.3f, 0.4f, 1);
    lc_mat4(GL_BACK, GL_SPECULAR, 0.2f, 0.3f, 0.3f, 1);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 10.0f);
    lc_flush_material();
    glColorMaterial(GL_FRONT_AND_BACK, GL_SPECULAR);
    glEnable(GL_COLOR_MATERIAL);
    static const float col[8][4] = {{0.8f, 0, 0, 1}, {0, 0.8f, 0, 1}, {0, 0, 0.8f, 1}, {0.8f, 0.8f, 0, 1},
                                    {0, 0.8f, 0.8f, 1}, {0.8f, 0, 0.8f, 1}, {0.4f, 0.4f, 0.4f, 1}, {0.8f, 0.4f, 0.2f, 1}};
    for (int i = 0; i < 16; i++) {
        int back = i >= 8;
        float a = 0.35f, s = back ? -1.0f : 1.0f;
        glNormal3f(s * sinf(a), 0, s * cosf(a));
        lc_cell_c(i % 4, i / 4, 0, 0, -3, 1, back, col[i % 8]);
    }
    GLfloat m[4];
    glGetMaterialfv(GL_FRONT, GL_SPECULAR == GL_AMBIENT_AND_DIFFUSE ? GL_DIFFUSE : GL_SPECULAR, m);
    lc_print("front after draw", m, 4);
    glGetMaterialfv(GL_BACK, GL_SPECULAR == GL_AMBIENT_AND_DIFFUSE ? GL_DIFFUSE : GL_SPECULAR, m);
    lc_print("back after draw", m, 4);
    return case_finish();
}
