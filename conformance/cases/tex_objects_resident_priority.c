/* clause: GL 1.5 §3.8.12 glAreTexturesResident (residences written only when some is not resident), glPrioritizeTextures clamps to [0,1], GL_TEXTURE_PRIORITY / GL_TEXTURE_RESIDENT queries, errors for unnamed textures and negative n */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    GLuint t[3]; glGenTextures(3, t);
    glBindTexture(GL_TEXTURE_2D, t[0]); tx_upload_random_2d(2, 2, 1);
    glBindTexture(GL_TEXTURE_2D, t[1]); tx_upload_random_2d(2, 2, 2);
    GLboolean r[3] = {7, 7, 7};
    GLboolean all = glAreTexturesResident(2, t, r);
    printf("resident %d: %d %d\n", all, r[0], r[1]);
    r[0] = r[1] = r[2] = 7;
    all = glAreTexturesResident(3, t, r); tx_err("AreTexturesResident with an unbound name");
    printf("resident with unbound %d: %d %d %d\n", all, r[0], r[1], r[2]);
    GLclampf pr[3] = {1.5f, -0.5f, 0.25f};
    glPrioritizeTextures(3, t, pr); tx_err("prioritize");
    glBindTexture(GL_TEXTURE_2D, t[0]);
    GLfloat f; glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, &f); printf("t0 priority %g\n", f);
    glBindTexture(GL_TEXTURE_2D, t[1]);
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, &f); printf("t1 priority %g\n", f);
    GLint i; glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_RESIDENT, &i); printf("t1 resident %d\n", i);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 0.75f);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, &i); printf("t1 priority as int %d\n", i);
    glPrioritizeTextures(-1, t, pr); tx_err("prioritize -1");
    glAreTexturesResident(-1, t, r); tx_err("resident -1");
    GLuint z = 0; all = glAreTexturesResident(1, &z, r); tx_err("resident of 0");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_RESIDENT, 1); tx_err("set TEXTURE_RESIDENT");
    return case_finish();
}
