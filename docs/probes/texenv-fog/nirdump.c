/* run: gcc -O1 -o nirdump nirdump.c -lOSMesa -lGLU -lGL -lm && ST_DEBUG=nir LP_NUM_THREADS=0 ./nirdump MODE 2>nir_MODE.txt
 * Draws one textured, fogged triangle so that the fixed-function programs are compiled; ST_DEBUG=nir prints the NIR. */
#include "common.h"
int main(int argc, char **argv) {
    int mode = argc > 1 ? atoi(argv[1]) : 0;
    ctx_open(8, 8, GL_UNSIGNED_BYTE);
    unsigned char tex[4*4] = {10,20,30,40, 50,60,70,80, 90,100,110,120, 130,140,150,160};
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glEnable(GL_TEXTURE_2D);
    if (mode == 0) { glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE); glEnable(GL_FOG); glFogi(GL_FOG_MODE, GL_LINEAR); }
    if (mode == 1) { glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE); glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGBA);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_CONSTANT); glTexEnvi(GL_TEXTURE_ENV, GL_RGB_SCALE, 2);
        glEnable(GL_FOG); glFogi(GL_FOG_MODE, GL_EXP); glEnable(GL_COLOR_SUM); }
    if (mode == 2) { glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGB); glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_ADD_SIGNED);
        glEnable(GL_FOG); glFogi(GL_FOG_MODE, GL_EXP2); glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP); glEnable(GL_TEXTURE_GEN_S);
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR); glEnable(GL_TEXTURE_GEN_T); }
    if (mode == 3) { glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE); }
    if (mode == 4) { glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND); glEnable(GL_FOG); glFogi(GL_FOG_MODE, GL_EXP);}
    glBegin(GL_TRIANGLES);
    glTexCoord2f(0,0); glVertex2f(-1,-1); glTexCoord2f(1,0); glVertex2f(1,-1); glTexCoord2f(0,1); glVertex2f(-1,1);
    glEnd(); glFinish();
    ctx_close(); return 0;
}
