/* clause: GL 2.1 §3.10 glFog parameters: defaults, values after calls, glFogi/iv conversions, the unclamped colour, errors (bad mode/source: GL_INVALID_ENUM, negative density: GL_INVALID_VALUE, bad pname, inside glBegin/glEnd), GL_FOG_HINT and push/pop of GL_FOG_BIT / GL_ENABLE_BIT; Mesa main/fog.c */
#include "case.h"
static void show(const char *what) {
    GLfloat v[4]; GLint iv[4]; GLboolean b;
    printf("-- %s\n", what);
    glGetFloatv(GL_FOG_COLOR, v); case_print4f("FOG_COLOR f", v);
    glGetIntegerv(GL_FOG_COLOR, iv); printf("FOG_COLOR i %d %d %d %d\n", iv[0], iv[1], iv[2], iv[3]);
    glGetIntegerv(GL_FOG_MODE, iv); printf("FOG_MODE 0x%x\n", iv[0]);
    glGetFloatv(GL_FOG_DENSITY, v); printf("FOG_DENSITY %.9g\n", v[0]);
    glGetFloatv(GL_FOG_START, v); printf("FOG_START %.9g\n", v[0]);
    glGetFloatv(GL_FOG_END, v); printf("FOG_END %.9g\n", v[0]);
    glGetIntegerv(GL_FOG_END, iv); printf("FOG_END i %d\n", iv[0]);
    glGetFloatv(GL_FOG_INDEX, v); printf("FOG_INDEX %.9g\n", v[0]);
    glGetIntegerv(GL_FOG_COORD_SRC, iv); printf("FOG_COORD_SRC 0x%x\n", iv[0]);
    glGetIntegerv(GL_FOG_HINT, iv); printf("FOG_HINT 0x%x\n", iv[0]);
    b = glIsEnabled(GL_FOG); printf("FOG enabled %d\n", b);
    case_errors(what);
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    show("defaults");
    GLfloat c[4] = {1.5f, -0.25f, 0.5f, 2.0f};
    glFogfv(GL_FOG_COLOR, c);
    GLint ic[4] = {0x7fffffff, 0, -0x40000000, 0x20000000};
    glFogiv(GL_FOG_COLOR, ic);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_DENSITY, 0.75f);
    glFogi(GL_FOG_START, 3); glFogf(GL_FOG_END, 7.6f);
    glFogf(GL_FOG_INDEX, 5.0f);
    glHint(GL_FOG_HINT, GL_NICEST);
    glEnable(GL_FOG);
    show("after calls");
    glFogi(GL_FOG_MODE, GL_LINE); case_errors("mode GL_LINE");
    glFogf(GL_FOG_DENSITY, -1.0f); case_errors("negative density");
    glFogi(GL_FOG_COORD_SRC, GL_FOG); case_errors("bad source");
    glFogf(GL_FOG_BIT, 1.0f); case_errors("bad pname");
    glFogf(GL_FOG_COLOR, 0.5f); case_errors("scalar colour");
    show("after errors");
    glPushAttrib(GL_FOG_BIT);
    glFogi(GL_FOG_MODE, GL_EXP2); glFogf(GL_FOG_DENSITY, 0.1f); glDisable(GL_FOG);
    glPopAttrib();
    show("after pop fog bit");
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_FOG); glFogf(GL_FOG_START, 1.0f);
    glPopAttrib();
    show("after pop enable bit");
    glBegin(GL_POINTS); glFogf(GL_FOG_START, 9.0f); glEnd();
    case_errors("glFog inside begin/end");
    glGetFloatv(GL_FOG_START, c); printf("FOG_START %.9g\n", c[0]);
    return case_finish();
}
