/* clause: GL 2.1 §2.14 everything together (mesa-behaviour.md §6 scene D): 8 lights with attenuation and spots, local viewer, separate specular, two-sided, colour material on the front; mesa-behaviour.md §1 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    lc_model4(GL_LIGHT_MODEL_AMBIENT, 0.1f, 0.1f, 0.1f, 1);
    lc_mat4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    glMaterialf(GL_BACK, GL_SHININESS, 5.0f);
    lc_mat4(GL_BACK, GL_DIFFUSE, 0.2f, 0.8f, 0.3f, 1);
    for (int i = 0; i < 8; i++) {
        GLenum L = GL_LIGHT0 + i;
        float a = (float)(i * M_PI / 4.0);
        lc_light4(L, GL_DIFFUSE, 0.12f + 0.04f * (i % 3), 0.08f + 0.04f * (i % 4), 0.2f - 0.02f * i, 1);
        lc_light4(L, GL_SPECULAR, 0.25f, 0.25f, 0.25f, 1);
        lc_light4(L, GL_AMBIENT, 0.02f, 0.02f, 0.02f, 1);
        lc_light4(L, GL_POSITION, 2.5f * cosf(a), 2.5f * sinf(a), -1.5f + 0.2f * i, (i == 7) ? 0.0f : 1.0f);
        glLightf(L, GL_CONSTANT_ATTENUATION, 0.8f);
        glLightf(L, GL_LINEAR_ATTENUATION, 0.1f * (i % 3));
        glLightf(L, GL_QUADRATIC_ATTENUATION, 0.02f * (i % 2));
        if (i % 3 == 1) {
            lc_light4(L, GL_SPOT_DIRECTION, -cosf(a), -sinf(a), -1.2f, 0);
            glLightf(L, GL_SPOT_CUTOFF, 35.0f + 5 * i);
            glLightf(L, GL_SPOT_EXPONENT, (float)(2 * i));
        }
        glEnable(L);
    }
    lc_flush_material();
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    /* an open bowl: the near half with its front faces culled shows the inside (back material) */
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
    glTranslatef(0, 0, -3);
    glRotatef(-30, 1, 0, 0);
    glColor4f(0.9f, 0.5f, 0.3f, 1);
    lc_sphere(1.0f);
    glCullFace(GL_BACK);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 64, 28);
    glColor4f(0.5f, 0.4f, 0.9f, 1);
    lc_sphere(1.0f);
    glDisable(GL_SCISSOR_TEST);
    return case_finish();
}
