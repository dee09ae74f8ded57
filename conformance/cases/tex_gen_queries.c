/* clause: GL 1.5 §2.11.4/§6.1.3 glTexGen state per unit: defaults (planes (1,0,0,0)/(0,1,0,0), EYE_LINEAR), glGetTexGen iv/fv/dv, the enables per unit, and errors: SPHERE_MAP on r, NORMAL_MAP on q, bad coord/pname */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    GLfloat v[4]; GLint iv[4]; GLdouble dv[4];
    static const GLenum c[4] = {GL_S, GL_T, GL_R, GL_Q};
    for (int i = 0; i < 4; i++) {
        glGetTexGeniv(c[i], GL_TEXTURE_GEN_MODE, iv); printf("coord %d mode 0x%x\n", i, iv[0]);
        glGetTexGenfv(c[i], GL_OBJECT_PLANE, v); case_print4f("  object plane", v);
        glGetTexGendv(c[i], GL_EYE_PLANE, dv); printf("  eye plane %g %g %g %g\n", dv[0], dv[1], dv[2], dv[3]);
    }
    glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glScalef(2, 4, 1); glTranslatef(1, 0, 0);
    GLdouble pe[4] = {1, 2, 3, 4};
    glTexGendv(GL_S, GL_EYE_PLANE, pe);
    glGetTexGenfv(GL_S, GL_EYE_PLANE, v); case_print4f("eye plane after set under scale/translate", v);
    glGetTexGeniv(GL_S, GL_EYE_PLANE, iv); case_print4i("as iv", iv);
    glLoadIdentity();
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP); tx_err("SPHERE_MAP on r");
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP); tx_err("NORMAL_MAP on q");
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP); tx_err("REFLECTION_MAP on q");
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP); tx_err("REFLECTION_MAP on r");
    glTexGeni(0x1234, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR); tx_err("bad coord");
    glTexGeni(GL_S, 0x1234, GL_OBJECT_LINEAR); tx_err("bad pname");
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_LINEAR); tx_err("bad mode");
    glTexGeni(GL_S, GL_OBJECT_PLANE, 1); tx_err("plane with scalar call");
    glActiveTexture(GL_TEXTURE3);
    glEnable(GL_TEXTURE_GEN_S); glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glActiveTexture(GL_TEXTURE0);
    printf("unit 0 gen s %d\n", glIsEnabled(GL_TEXTURE_GEN_S));
    glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, iv); printf("unit 0 s mode 0x%x\n", iv[0]);
    glActiveTexture(GL_TEXTURE3);
    printf("unit 3 gen s %d\n", glIsEnabled(GL_TEXTURE_GEN_S));
    glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, iv); printf("unit 3 s mode 0x%x\n", iv[0]);
    tx_err("end");
    return case_finish();
}
