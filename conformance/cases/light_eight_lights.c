/* clause: GL 2.1 §2.14.1 all eight lights at once (GL_MAX_LIGHTS = 8), each a different colour and kind, summed in index order; mesa-behaviour.md §1.2, §2 */
#include "light_common.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    lc_sphere_view();
    glEnable(GL_LIGHTING);
    lc_black_material();
    lc_mat4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1);
    lc_mat4(GL_FRONT, GL_SPECULAR, 0.4f, 0.4f, 0.4f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    GLint max;
    glGetIntegerv(GL_MAX_LIGHTS, &max);
    printf("max lights %d\n", max);
    for (int i = 0; i < 8; i++) {
        GLenum L = GL_LIGHT0 + i;
        float a = (float)(i * M_PI / 4.0);
        float r = (i & 1) ? 0.5f : 0.1f, g = (i & 2) ? 0.5f : 0.1f, b = (i & 4) ? 0.5f : 0.1f;
        lc_light4(L, GL_DIFFUSE, r, g, b, 1);
        lc_light4(L, GL_SPECULAR, r, g, b, 1);
        if (i % 2) lc_light4(L, GL_POSITION, 2 * cosf(a), 2 * sinf(a), -2, 1);
        else lc_light4(L, GL_POSITION, cosf(a), sinf(a), 0.7f, 0);
        if (i == 3) {
            lc_light4(L, GL_SPOT_DIRECTION, -cosf(a), -sinf(a), -1, 0);
            glLightf(L, GL_SPOT_CUTOFF, 30.0f);
        }
        if (i == 5) glLightf(L, GL_LINEAR_ATTENUATION, 0.5f);
        glEnable(L);
    }
    lc_sphere_at3(1.0f);
    return case_finish();
}
