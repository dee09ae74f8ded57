/* run: gcc -O1 -o p_texel p_texel.c -lOSMesa -lGLU -lGL -lm && LP_NUM_THREADS=0 ./p_texel > p_texel.out
 * What float reaches the fragment shader for an 8-bit texel: REPLACE into a GL_FLOAT colour buffer,
 * every byte value 0..255, for each base internal format. Compares with c/255 (exact) and c*(1/255f). */
#include "common.h"
static const GLenum fmts[] = {GL_RGBA, GL_RGB, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY,
                              GL_RGBA8, GL_RGB8, GL_ALPHA8, GL_LUMINANCE8, GL_LUMINANCE8_ALPHA8, GL_INTENSITY8};
static const char *fn[] = {"RGBA","RGB","ALPHA","LUM","LUM_ALPHA","INTENSITY","RGBA8","RGB8","ALPHA8","L8","L8A8","I8"};
int main(void) {
    ctx_open(16, 16, GL_FLOAT);
    printf("renderer %s\n", drv_name());
    unsigned char tex[256*4];
    for (int i = 0; i < 256; i++) { tex[i*4]=i; tex[i*4+1]=255-i; tex[i*4+2]=(i*7)&255; tex[i*4+3]=(i*13+5)&255; }
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glColor4f(0.25f, 0.5f, 0.75f, 0.125f);
    for (int f = 0; f < 12; f++) {
        glTexImage2D(GL_TEXTURE_2D, 0, fmts[f], 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_QUADS);
        glTexCoord2f(0,0); glVertex2f(-1,-1); glTexCoord2f(1,0); glVertex2f(1,-1);
        glTexCoord2f(1,1); glVertex2f(1,1); glTexCoord2f(0,1); glVertex2f(-1,1);
        glEnd(); glFinish();
        int ex_div = 0, ex_mul = 0, n = 0; float worst = 0;
        for (int i = 0; i < 256; i++) {
            float *p = pxf(i & 15, i >> 4);
            /* expected (as bytes) per GL table 3.23 REPLACE: L->rgb=L,a=Cf ; I -> rgba = I ; A -> rgb=Cf */
            int r=i,g=255-i,b=(i*7)&255,a=(i*13+5)&255; float pc[4]={0.25f,0.5f,0.75f,0.125f};
            float e_div[4], e_mul[4]; int src[4]; int usep[4]={0,0,0,0};
            switch (f % 6) {
            case 0: src[0]=r;src[1]=g;src[2]=b;src[3]=a; break;
            case 1: src[0]=r;src[1]=g;src[2]=b;usep[3]=1; break;
            case 2: usep[0]=usep[1]=usep[2]=1; src[3]=a; break;   /* ALPHA: alpha from R? see output */
            case 3: src[0]=src[1]=src[2]=r; usep[3]=1; break;
            case 4: src[0]=src[1]=src[2]=r; src[3]=g; break;
            case 5: src[0]=src[1]=src[2]=src[3]=r; break;
            }
            for (int k = 0; k < 4; k++) {
                e_div[k] = usep[k] ? pc[k] : (float)src[k] / 255.0f;
                e_mul[k] = usep[k] ? pc[k] : (float)src[k] * (1.0f/255.0f);
                n++;
                if (p[k] == e_div[k]) ex_div++;
                if (p[k] == e_mul[k]) ex_mul++;
                float d = fabsf(p[k]-e_mul[k]); if (d > worst) worst = d;
            }
            if (i == 3 || i == 100) printf("  %s texel %d: got %.9g %.9g %.9g %.9g\n", fn[f], i, p[0],p[1],p[2],p[3]);
        }
        printf("%-10s channels=%d  ==c/255: %d   ==c*(1/255f): %d   worst|d| vs mul %.3g\n", fn[f], n, ex_div, ex_mul, worst);
    }
    ctx_close(); return 0;
}
