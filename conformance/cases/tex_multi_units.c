/* clause: GL 1.3 §2.7/§3.8.15 multitexture: glActiveTexture selects the unit for binds, env and enables; glMultiTexCoord2f per unit; units 0-2 chained MODULATE/ADD/DECAL; GL_MAX_TEXTURE_UNITS and the active-unit query; /work/probes/texenv-fog/FINDINGS.md §2 */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    GLint n; glGetIntegerv(GL_MAX_TEXTURE_UNITS, &n); printf("GL_MAX_TEXTURE_UNITS %d\n", n);
    static const GLenum mode[3] = {GL_MODULATE, GL_ADD, GL_DECAL};
    static const GLenum fmt[3] = {GL_RGB, GL_LUMINANCE, GL_RGBA};
    for (int u = 0; u < 3; u++) {
        glActiveTexture(GL_TEXTURE0 + u);
        tx_new_random_tex(fmt[u], 400 + u);
        if (u == 1) tx_filter(GL_NEAREST, GL_NEAREST);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode[u]);
        glEnable(GL_TEXTURE_2D);
    }
    GLint a; glGetIntegerv(GL_ACTIVE_TEXTURE, &a); printf("active 0x%x\n", a);
    glBegin(GL_QUADS);
    glColor4f(0.9f, 0.5f, 0.3f, 1); glMultiTexCoord2f(GL_TEXTURE0, 0.01f, 0.02f); glMultiTexCoord2f(GL_TEXTURE1, 0.5f, -0.3f); glMultiTexCoord2f(GL_TEXTURE2, 0.03f, 0.01f); glVertex2f(1, 1);
    glColor4f(0.2f, 0.9f, 0.3f, 1); glMultiTexCoord2f(GL_TEXTURE0, 1.01f, 0.02f); glMultiTexCoord2f(GL_TEXTURE1, 2.5f, 0.7f); glMultiTexCoord2f(GL_TEXTURE2, 0.03f, 2.01f); glVertex2f(63, 1);
    glColor4f(0.3f, 0.2f, 0.9f, 1); glMultiTexCoord2f(GL_TEXTURE0, 1.01f, 1.02f); glMultiTexCoord2f(GL_TEXTURE1, 1.5f, 2.7f); glMultiTexCoord2f(GL_TEXTURE2, 2.03f, 2.01f); glVertex2f(63, 63);
    glColor4f(0.9f, 0.9f, 0.3f, 1); glMultiTexCoord2f(GL_TEXTURE0, 0.01f, 1.02f); glMultiTexCoord2f(GL_TEXTURE1, -0.5f, 1.7f); glMultiTexCoord2f(GL_TEXTURE2, 2.03f, 0.01f); glVertex2f(1, 63);
    glEnd();
    GLfloat c[4];
    glActiveTexture(GL_TEXTURE1); glGetFloatv(GL_CURRENT_TEXTURE_COORDS, c); case_print4f("unit 1 current texcoord", c);
    glActiveTexture(GL_TEXTURE2); glGetFloatv(GL_CURRENT_TEXTURE_COORDS, c); case_print4f("unit 2 current texcoord", c);
    GLint b; glGetIntegerv(GL_TEXTURE_BINDING_2D, &b); printf("unit 2 binding %d\n", b);
    printf("unit 2 2D enabled %d\n", glIsEnabled(GL_TEXTURE_2D));
    glActiveTexture(GL_TEXTURE0 + n); tx_err("glActiveTexture(GL_TEXTURE0 + max units)");
    glActiveTexture(GL_TEXTURE0 + 31); tx_err("glActiveTexture(GL_TEXTURE31)");
    return case_finish();
}
