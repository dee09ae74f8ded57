/* clause: GL 2.1 §4.1.8 glBlendFunc(GL_ONE, GL_ONE) and §4.1.6 glDepthFunc(GL_EQUAL) over a first pass, §2.14.1 lighting with only the ambient terms (diffuse, specular, emission 0; light model and light ambients, a spot light's attenuation), §3.8.13 COMBINE MODULATE(PREVIOUS, TEXTURE) on unit 1: the two passes `fixedgl render` draws for a glTF occlusionTexture (docs/gltf-mapping.md Textures) */
#include "case.h"

static void quad(void) {
    const GLfloat pos[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
    const GLfloat nrm[] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    const GLfloat uv[] = {0, 1, 1, 1, 1, 0, 0, 0};
    const GLuint idx[] = {0, 1, 2, 0, 2, 3};
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glNormalPointer(GL_FLOAT, 0, nrm);
    for (int u = 0; u < 2; u++) {
        glClientActiveTexture(GL_TEXTURE0 + u);
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glTexCoordPointer(2, GL_FLOAT, 0, uv);
    }
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_INT, idx);
}

static void material(const GLfloat *amb, const GLfloat *dif, const GLfloat *spec) {
    const GLfloat black[] = {0, 0, 0, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, amb);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, black);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 15.0f);
}

int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glClearColor(0.06f, 0.06f, 0.08f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_CULL_FACE);
    const GLfloat model_amb[] = {0.5f, 0.45f, 0.4f, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_amb);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);

    /* Base colour 8×8 (NPOT-free), occlusion 4×4 luminance-like RGB, both NEAREST. */
    static unsigned char base[8 * 8 * 4], occ[4 * 4 * 4];
    for (int i = 0; i < 64; i++) {
        base[i * 4 + 0] = (unsigned char)(120 + (i % 8) * 15);
        base[i * 4 + 1] = (unsigned char)(200 - (i / 8) * 20);
        base[i * 4 + 2] = 90;
        base[i * 4 + 3] = 255;
    }
    for (int i = 0; i < 16; i++) {
        unsigned char v = (unsigned char)(i * 17);
        occ[i * 4 + 0] = occ[i * 4 + 1] = occ[i * 4 + 2] = v;
        occ[i * 4 + 3] = 255;
    }
    GLuint t[2];
    glGenTextures(2, t);
    const unsigned char *img[2] = {base, occ};
    int size[2] = {8, 4};
    for (int k = 0; k < 2; k++) {
        glActiveTexture(GL_TEXTURE0 + k);
        glBindTexture(GL_TEXTURE_2D, t[k]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, size[k], size[k], 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     img[k]);
    }

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    const GLfloat l0[] = {0.3f, 0.4f, 1, 0}, amb1[] = {0.3f, 0.3f, 0.35f, 1};
    const GLfloat p1[] = {0.5f, 0.5f, -1.5f, 1}, d1[] = {-0.2f, -0.2f, -1};
    glLightfv(GL_LIGHT0, GL_POSITION, l0);
    glLightfv(GL_LIGHT1, GL_POSITION, p1);
    glLightfv(GL_LIGHT1, GL_AMBIENT, amb1);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, d1);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 40);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 8);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.5f);
    glTranslatef(0, 0, -3);
    glRotatef(-35, 1, 0.3f, 0);

    const GLfloat col[] = {0.7f, 0.6f, 0.5f, 1}, zero[] = {0, 0, 0, 1}, spec[] = {0.4f, 0.4f, 0.4f, 1};
    /* Unit 0: base × colour, both passes. */
    glActiveTexture(GL_TEXTURE0);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_MODULATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_PRIMARY_COLOR);

    /* Pass 1: no ambient term. */
    material(zero, col, spec);
    quad();

    /* Pass 2: the ambient terms alone, × occlusion on unit 1, added where pass 1 drew. */
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_MODULATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_PREVIOUS);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_PREVIOUS);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glDepthFunc(GL_EQUAL);
    glDepthMask(GL_FALSE);
    material(col, zero, zero);
    quad();
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    glDisable(GL_BLEND);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_TEXTURE_2D);
    return case_finish();
}
