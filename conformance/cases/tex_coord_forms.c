/* clause: GL 1.5 §2.7 glTexCoord{1,2,3,4}{s,i,f,d}[v] and glMultiTexCoord{1,2,3,4}{s,i,f,d}[v] set the current coordinates (missing t,r = 0, q = 1; integers not normalized), queried per unit; a few drawn with NEAREST/REPLACE */
#include "tex.h"
static void show(const char *what) { GLfloat c[4]; glGetFloatv(GL_CURRENT_TEXTURE_COORDS, c); case_print4f(what, c); }
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    GLshort sv[4] = {1, -2, 3, 4}; GLint iv[4] = {-5, 6, 7, 2}; GLfloat fv[4] = {0.25f, 0.5f, 0.75f, 2}; GLdouble dv[4] = {0.125, 1.5, -2.25, 0.5};
    glTexCoord1s(3); show("1s"); glTexCoord1i(-2); show("1i"); glTexCoord1f(0.5f); show("1f"); glTexCoord1d(0.25); show("1d");
    glTexCoord1sv(sv); show("1sv"); glTexCoord1iv(iv); show("1iv"); glTexCoord1fv(fv); show("1fv"); glTexCoord1dv(dv); show("1dv");
    glTexCoord2s(1, 2); show("2s"); glTexCoord2i(3, -4); show("2i"); glTexCoord2d(0.1, 0.2); show("2d");
    glTexCoord2sv(sv); show("2sv"); glTexCoord2iv(iv); show("2iv"); glTexCoord2fv(fv); show("2fv"); glTexCoord2dv(dv); show("2dv");
    glTexCoord3s(1, 2, 3); show("3s"); glTexCoord3i(4, 5, 6); show("3i"); glTexCoord3f(0.1f, 0.2f, 0.3f); show("3f"); glTexCoord3d(1.5, 2.5, 3.5); show("3d");
    glTexCoord3sv(sv); show("3sv"); glTexCoord3iv(iv); show("3iv"); glTexCoord3fv(fv); show("3fv"); glTexCoord3dv(dv); show("3dv");
    glTexCoord4s(1, 2, 3, 4); show("4s"); glTexCoord4i(4, 5, 6, 7); show("4i"); glTexCoord4d(1.5, 2.5, 3.5, 4.5); show("4d");
    glTexCoord4sv(sv); show("4sv"); glTexCoord4iv(iv); show("4iv"); glTexCoord4fv(fv); show("4fv"); glTexCoord4dv(dv); show("4dv");
    glActiveTexture(GL_TEXTURE3);
    glMultiTexCoord1s(GL_TEXTURE3, 9); show("m1s"); glMultiTexCoord2i(GL_TEXTURE3, 1, 2); show("m2i"); glMultiTexCoord3d(GL_TEXTURE3, 0.5, 0.25, 0.125); show("m3d");
    glMultiTexCoord4f(GL_TEXTURE3, 1, 2, 3, 4); show("m4f"); glMultiTexCoord1dv(GL_TEXTURE3, dv); show("m1dv"); glMultiTexCoord2sv(GL_TEXTURE3, sv); show("m2sv");
    glMultiTexCoord3iv(GL_TEXTURE3, iv); show("m3iv"); glMultiTexCoord4fv(GL_TEXTURE3, fv); show("m4fv"); glMultiTexCoord4dv(GL_TEXTURE3, dv); show("m4dv");
    glMultiTexCoord2f(GL_TEXTURE0 + 8, 1, 1); tx_err("MultiTexCoord unit 8");
    glMultiTexCoord2f(GL_TEXTURE0 + 31, 1, 1); tx_err("MultiTexCoord unit 31");
    show("unit 3 after bad units");
    glActiveTexture(GL_TEXTURE0);
    show("unit 0");
    tx_new_random_tex(GL_RGB, 2401); tx_filter(GL_NEAREST, GL_NEAREST); glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBegin(GL_QUADS);
    glTexCoord2s(0, 0); glVertex2f(1, 1);
    glTexCoord2i(2, 0); glVertex2f(31, 1);
    glTexCoord4d(1.0, 1.0, 0, 0.5); glVertex2f(31, 31);
    glTexCoord1f(-0.3f); glVertex2f(1, 31);
    glEnd();
    return case_finish();
}
