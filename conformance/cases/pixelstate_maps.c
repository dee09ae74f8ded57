/* clause: GL 2.1 §3.6.3 table 6.18 glPixelMap{f,ui,us}v and glGetPixelMap{f,ui,us}v for all ten maps: sizes 1..256 (INVALID_VALUE outside, checked before the map enum), powers of two required for S_TO_S and I_TO_* but not I_TO_I, colour maps clamped to [0,1], ui/us conversions both ways, GL_PIXEL_MAP_*_SIZE queries, defaults; docs/mesa-findings.md "Pixel path" §4 */
#include "pixel.h"
static const GLenum M[] = {GL_PIXEL_MAP_I_TO_I, GL_PIXEL_MAP_S_TO_S, GL_PIXEL_MAP_I_TO_R, GL_PIXEL_MAP_I_TO_G, GL_PIXEL_MAP_I_TO_B,
                           GL_PIXEL_MAP_I_TO_A, GL_PIXEL_MAP_R_TO_R, GL_PIXEL_MAP_G_TO_G, GL_PIXEL_MAP_B_TO_B, GL_PIXEL_MAP_A_TO_A};
static const GLenum S[] = {GL_PIXEL_MAP_I_TO_I_SIZE, GL_PIXEL_MAP_S_TO_S_SIZE, GL_PIXEL_MAP_I_TO_R_SIZE, GL_PIXEL_MAP_I_TO_G_SIZE, GL_PIXEL_MAP_I_TO_B_SIZE,
                           GL_PIXEL_MAP_I_TO_A_SIZE, GL_PIXEL_MAP_R_TO_R_SIZE, GL_PIXEL_MAP_G_TO_G_SIZE, GL_PIXEL_MAP_B_TO_B_SIZE, GL_PIXEL_MAP_A_TO_A_SIZE};
static void dump(int m) {
    GLint n; glGetIntegerv(S[m], &n);
    GLfloat f[256]; GLuint u[256]; GLushort s[256];
    glGetPixelMapfv(M[m], f); glGetPixelMapuiv(M[m], u); glGetPixelMapusv(M[m], s);
    printf("  map 0x%04x size %d:", M[m], n);
    for (int i = 0; i < n && i < 6; i++) printf(" [%.9g %u %u]", f[i], u[i], s[i]);
    printf(" fnv %08x %08x %08x\n", px_fnv(f, n * 4), px_fnv(u, n * 4), px_fnv(s, n * 2));
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    printf("defaults\n"); for (int m = 0; m < 10; m++) dump(m);
    GLfloat fv[8] = {-0.5f, 0, 0.25f, 1, 1.5f, 7.9f, 300.7f, -3};
    for (int m = 0; m < 10; m++) { glPixelMapfv(M[m], 8, fv); printf("fv"); px_err(""); dump(m); }
    GLuint uv[4] = {0, 1, 0x7fffffffu, 0xffffffffu};
    for (int m = 0; m < 10; m++) { glPixelMapuiv(M[m], 4, uv); printf("uiv"); px_err(""); dump(m); }
    GLushort sv[2] = {0x8000, 0xffff};
    for (int m = 0; m < 10; m++) { glPixelMapusv(M[m], 2, sv); printf("usv"); px_err(""); dump(m); }
    GLfloat big[256]; for (int i = 0; i < 256; i++) big[i] = i / 255.0f;
    glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 256, big); px_err("I_TO_I 256");
    glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 257, big); px_err("I_TO_I 257");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, big); px_err("R_TO_R 0");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, -1, big); px_err("R_TO_R -1");
    glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 3, big); px_err("I_TO_I 3 (not a power of two)");
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 3, big); px_err("S_TO_S 3");
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 6, big); px_err("I_TO_G 6");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 6, big); px_err("R_TO_R 6");
    glPixelMapfv(0x1234, 4, big); px_err("bogus map");
    glPixelMapfv(0x1234, 0, big); px_err("bogus map, size 0");
    glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 300, uv); px_err("S_TO_S 300 uiv");
    glGetPixelMapfv(0x1234, big); px_err("get bogus map");
    glBegin(GL_POINTS); glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 1, big); glEnd(); px_err("inside Begin/End");
    glBegin(GL_POINTS); glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, big); glEnd(); px_err("get inside Begin/End");
    printf("after the errors\n"); for (int m = 0; m < 10; m++) dump(m);
    return case_finish();
}
