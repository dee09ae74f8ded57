/* run: gcc -O1 -o p_dummy p_dummy.c -lOSMesa -lGL -lm && LP_NUM_THREADS=0 ./p_dummy > p_dummy.out
 * GL_COMBINE source GL_TEXTURE1 while unit 1 is disabled (or incomplete): what value does the ff shader read?
 * ff_fragment_shader.cpp:733 assigns a scalar 0.0 to a vec4 "dummy_tex": only .x is written. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>
static void run(const char *what, GLenum func, GLenum op, GLenum afunc, GLenum aop, int scale) {
    glActiveTexture(GL_TEXTURE0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, func); glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, afunc);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE1); glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, op);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR); glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_TEXTURE1); glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, aop);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR); glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_ALPHA, GL_SRC_ALPHA);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, scale);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (int v = 0; v < 4; v++) { glColor4f(0.2f, 0.4f, 0.6f, 0.8f); glVertex2f(v == 1 || v == 2 ? 1 : -1, v >= 2 ? 1 : -1); }
    glEnd(); glFinish();
    float *p = pxf(2, 2);
    printf("%-40s -> %g %g %g %g\n", what, p[0], p[1], p[2], p[3]);
}
int main(void) {
    ctx_open(4, 4, GL_FLOAT);
    unsigned char t[4] = {100, 150, 200, 250};
    GLuint tx; glGenTextures(1, &tx); glBindTexture(GL_TEXTURE_2D, tx);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
    glEnable(GL_TEXTURE_2D);
    printf("unit0 enabled (texel 100,150,200,250), unit1 disabled; primary (0.2,0.4,0.6,0.8); float buffer\n");
    run("REPLACE(TEX1:C)/REPLACE(TEX1:A)", GL_REPLACE, GL_SRC_COLOR, GL_REPLACE, GL_SRC_ALPHA, 1);
    run("REPLACE(TEX1:1-C)/REPLACE(TEX1:1-A)", GL_REPLACE, GL_ONE_MINUS_SRC_COLOR, GL_REPLACE, GL_ONE_MINUS_SRC_ALPHA, 1);
    run("ADD(TEX1:C,PRIM)/ADD(TEX1:A,PRIM)", GL_ADD, GL_SRC_COLOR, GL_ADD, GL_SRC_ALPHA, 1);
    run("MODULATE(TEX1:C,PRIM)/MODULATE", GL_MODULATE, GL_SRC_COLOR, GL_MODULATE, GL_SRC_ALPHA, 1);
    run("MODULATE(TEX1:1-C,PRIM)/MODULATE(1-A)", GL_MODULATE, GL_ONE_MINUS_SRC_COLOR, GL_MODULATE, GL_ONE_MINUS_SRC_ALPHA, 1);
    run("REPLACE(TEX1:A) rgb", GL_REPLACE, GL_SRC_ALPHA, GL_REPLACE, GL_SRC_ALPHA, 1);
    run("DOT3_RGB(TEX1:C,PRIM)", GL_DOT3_RGB, GL_SRC_COLOR, GL_REPLACE, GL_SRC_ALPHA, 1);
    run("DOT3_RGB(TEX1:1-C,PRIM)", GL_DOT3_RGB, GL_ONE_MINUS_SRC_COLOR, GL_REPLACE, GL_SRC_ALPHA, 1);
    run("SUBTRACT(TEX1:C,PRIM) scale 4", GL_SUBTRACT, GL_SRC_COLOR, GL_SUBTRACT, GL_SRC_ALPHA, 4);
    fflush(stdout); return 0; /* OSMesaDestroyContext crashes here (unrelated) */
}
