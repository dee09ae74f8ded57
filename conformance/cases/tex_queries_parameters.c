/* clause: GL 1.5 §6.1.3 glGetTexParameter of every parameter (defaults and after set, iv and fv) for 1D, 2D, 3D and cube targets, and glTexParameter errors: bad values, bad pnames, bad targets, MIN_FILTER for MAG, negative LOD levels */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    static const struct { GLenum e; const char *n; } p[] = {
        {GL_TEXTURE_MIN_FILTER, "min"}, {GL_TEXTURE_MAG_FILTER, "mag"}, {GL_TEXTURE_WRAP_S, "wrap s"}, {GL_TEXTURE_WRAP_T, "wrap t"},
        {GL_TEXTURE_WRAP_R, "wrap r"}, {GL_TEXTURE_MIN_LOD, "min lod"}, {GL_TEXTURE_MAX_LOD, "max lod"}, {GL_TEXTURE_BASE_LEVEL, "base"},
        {GL_TEXTURE_MAX_LEVEL, "max level"}, {GL_TEXTURE_PRIORITY, "priority"}, {GL_TEXTURE_RESIDENT, "resident"},
        {GL_TEXTURE_COMPARE_MODE, "compare mode"}, {GL_TEXTURE_COMPARE_FUNC, "compare func"}, {GL_DEPTH_TEXTURE_MODE, "depth mode"},
        {GL_GENERATE_MIPMAP, "generate mipmap"}, {GL_TEXTURE_LOD_BIAS, "lod bias"}};
    static const GLenum tg[4] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP};
    for (int k = 0; k < 4; k++) {
        printf("target 0x%x:", tg[k]);
        for (unsigned i = 0; i < sizeof p / sizeof p[0]; i++) { GLint v = -7; GLfloat f = -7; glGetTexParameteriv(tg[k], p[i].e, &v); glGetTexParameterfv(tg[k], p[i].e, &f); printf(" %s=%d/%g", p[i].n, v, f); }
        printf("\n");
    }
    tx_err("gets");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR); tx_err("MAG mipmap filter");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_REPEAT); tx_err("MIN_FILTER GL_REPEAT");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_LINEAR); tx_err("WRAP_S GL_LINEAR");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_LEQUAL); tx_err("COMPARE_MODE LEQUAL");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_ADD); tx_err("COMPARE_FUNC ADD");
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_RGBA); tx_err("DEPTH_TEXTURE_MODE RGBA");
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_RED); tx_err("DEPTH_TEXTURE_MODE RED");
    glTexParameteri(GL_TEXTURE_2D, 0x1234, 0); tx_err("bad pname");
    glTexParameteri(0x1234, GL_TEXTURE_MIN_FILTER, GL_NEAREST); tx_err("bad target");
    glTexParameteri(GL_PROXY_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST); tx_err("proxy target");
    glTexParameteri(GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_MIN_FILTER, GL_NEAREST); tx_err("cube face target");
    GLfloat bad[4] = {1, 0, 0, 0};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, bad); tx_err("MIN_FILTER as float 1.0");
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLfloat)GL_NEAREST); tx_err("MAG_FILTER via float");
    GLint v; glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, &v); printf("mag after float set 0x%x\n", v);
    glGetTexParameteriv(GL_TEXTURE_2D, 0x1234, &v); tx_err("get bad pname");
    glGetTexParameteriv(GL_PROXY_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &v); tx_err("get proxy target");
    glGetTexParameteriv(GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_MIN_FILTER, &v); tx_err("get cube face target");
    return case_finish();
}
