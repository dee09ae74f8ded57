/* clause: GL 1.5 §3.8.4/§6.1.3 LOD parameter queries and errors: MIN/MAX_LOD, BASE/MAX_LEVEL, GL_TEXTURE_LOD_BIAS (object and unit), GL_MAX_TEXTURE_LOD_BIAS, negative levels */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    GLfloat f = -7; GLint i = -7;
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, &f); printf("min lod %g\n", f);
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, &f); printf("max lod %g\n", f);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, &i); printf("max level %d\n", i);
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, &f); printf("object lod bias %g\n", f);
    glGetFloatv(GL_MAX_TEXTURE_LOD_BIAS, &f); printf("GL_MAX_TEXTURE_LOD_BIAS %g\n", f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 2.7f); glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, -1.2f);
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, &f); printf("min lod %g\n", f);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, &i); printf("max lod as int %d\n", i);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1); tx_err("base level -1");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, -1); tx_err("max level -1");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 5); glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 3); tx_err("base 5 > max 3");
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, &i); printf("base level %d\n", i);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 100.0f); glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, &f); printf("object bias after 100: %g\n", f);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, -3.5f);
    glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, &f); printf("unit bias %g\n", f);
    glTexEnvi(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_ENV_MODE, GL_ADD); tx_err("FILTER_CONTROL with ENV_MODE");
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_LOD_BIAS, 1.0f); tx_err("TEXTURE_ENV with LOD_BIAS");
    tx_err("end");
    return case_finish();
}
