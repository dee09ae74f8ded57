/* clause: GL 2.1 §3.8.13 GL_COMBINE on two units (unit 0 MODULATE(TEXTURE, PRIMARY_COLOR), unit 1 ADD(PREVIOUS, TEXTURE) with alpha REPLACE(PREVIOUS)), §3.8.8 GL_GENERATE_MIPMAP with LINEAR_MIPMAP_LINEAR, §2.11.2 the texture matrix, §2.8 texture-coordinate arrays through glClientActiveTexture, §3.9 separate specular after texturing, §4.1.4 alpha test on the textured alpha: the call sequence `fixedgl render` issues for a glTF baseColorTexture with KHR_texture_transform and an emissive factor (docs/gltf-mapping.md Textures) */
#include "case.h"

static GLuint make_texture(int w, int h, const unsigned char *texels, GLenum wrap_s, GLenum wrap_t,
                           GLenum mag, GLenum min) {
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)wrap_s);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (GLint)wrap_t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint)mag);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)min);
    if (min != GL_NEAREST && min != GL_LINEAR)
        glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    return t;
}

static void combine(const GLenum *pv, int n) {
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    for (int i = 0; i < n; i += 2) glTexEnvi(GL_TEXTURE_ENV, pv[i], (GLint)pv[i + 1]);
}

/* A lit quad in the plane z = 0 from (x0, y0) to (x1, y1), UV (0, 0) at its top-left. */
static void quad(float x0, float y0, float x1, float y1, int emissive_unit) {
    const GLfloat pos[] = {x0, y0, 0, x1, y0, 0, x1, y1, 0, x0, y1, 0};
    const GLfloat nrm[] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    const GLfloat uv[] = {0, 1, 1, 1, 1, 0, 0, 0};
    const GLuint idx[] = {0, 1, 2, 0, 2, 3};
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glNormalPointer(GL_FLOAT, 0, nrm);
    glClientActiveTexture(GL_TEXTURE0);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, uv);
    glClientActiveTexture(GL_TEXTURE1);
    if (emissive_unit) {
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glTexCoordPointer(2, GL_FLOAT, 0, uv);
    } else {
        glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    }
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_INT, idx);
}

int main(int argc, char **argv) {
    case_begin(argc, argv, 128, 128);
    glClearColor(0.06f, 0.06f, 0.08f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    const GLfloat amb[] = {0.8f, 0.7f, 0.6f, 0.9f}, spec[] = {0.5f, 0.5f, 0.5f, 1.0f};
    const GLfloat black[] = {0, 0, 0, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, amb);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, amb);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, black);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 26.7f);

    /* A 16×12 (not a power of two) checker with an alpha ramp, and a glow. */
    static unsigned char base[16 * 12 * 4], glow[8 * 8 * 4];
    for (int y = 0; y < 12; y++)
        for (int x = 0; x < 16; x++) {
            unsigned char *p = base + (y * 16 + x) * 4;
            int on = ((x / 2) + (y / 2)) % 2;
            p[0] = on ? 230 : 250;
            p[1] = on ? 60 : 240;
            p[2] = on ? 40 : 220;
            p[3] = (unsigned char)(x * 17);
        }
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++) {
            float dx = x + 0.5f - 4, dy = y + 0.5f - 4, v = 1 - sqrtf(dx * dx + dy * dy) / 4;
            if (v < 0) v = 0;
            unsigned char *p = glow + (y * 8 + x) * 4;
            p[0] = (unsigned char)(255 * v + 0.5f);
            p[1] = (unsigned char)(220 * v + 0.5f);
            p[2] = (unsigned char)(120 * v + 0.5f);
            p[3] = 255;
        }
    const unsigned char emission[4] = {60, 30, 0, 255};

    glActiveTexture(GL_TEXTURE0);
    GLuint tb = make_texture(16, 12, base, GL_REPEAT, GL_MIRRORED_REPEAT, GL_LINEAR,
                             GL_LINEAR_MIPMAP_LINEAR);
    glActiveTexture(GL_TEXTURE1);
    GLuint te = make_texture(1, 1, emission, GL_REPEAT, GL_REPEAT, GL_NEAREST, GL_NEAREST);
    GLuint tg = make_texture(8, 8, glow, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE, GL_LINEAR,
                             GL_LINEAR_MIPMAP_LINEAR);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    const GLfloat headlight[] = {0, 0, 1, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, headlight);

    /* Unit 0: base colour × texture (alpha too: a MASK material). */
    const GLenum unit0[] = {GL_COMBINE_RGB, GL_MODULATE,    GL_SOURCE0_RGB,   GL_TEXTURE,
                            GL_SOURCE1_RGB, GL_PRIMARY_COLOR, GL_COMBINE_ALPHA, GL_MODULATE,
                            GL_SOURCE0_ALPHA, GL_TEXTURE,   GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR};
    /* Unit 1: + emission, alpha kept. */
    const GLenum unit1[] = {GL_COMBINE_RGB,   GL_ADD,     GL_SOURCE0_RGB,   GL_PREVIOUS,
                            GL_SOURCE1_RGB,   GL_TEXTURE, GL_COMBINE_ALPHA, GL_REPLACE,
                            GL_SOURCE0_ALPHA, GL_PREVIOUS};
    /* KHR_texture_transform offset (0.1, 0.2), rotation 0.3, scale (2, 1.5) as fixedgl loads it. */
    const float r = 0.3f, c = cosf(r), s = sinf(r);
    const GLfloat tm[16] = {c * 2, -s * 2, 0, 0, s * 1.5f, c * 1.5f, 0, 0, 0, 0, 1, 0, 0.1f, 0.2f, 0, 1};

    /* Left: a floor-like quad tilted away (minified: several mip levels), alpha-tested. */
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GEQUAL, 0.5f);
    glActiveTexture(GL_TEXTURE0);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tb);
    combine(unit0, 12);
    glMatrixMode(GL_TEXTURE);
    glLoadMatrixf(tm);
    glMatrixMode(GL_MODELVIEW);
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, te);
    combine(unit1, 10);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glTranslatef(-0.55f, -0.2f, -3.0f);
    glRotatef(-70, 1, 0, 0);
    glRotatef(20, 0, 0, 1);
    quad(-0.6f, -1.5f, 0.6f, 1.5f, 0);
    glPopMatrix();
    glDisable(GL_ALPHA_TEST);

    /* Right: an emissive lamp by texture (unit 0 off, black lit colour + the glow on unit 1). */
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_TEXTURE_2D);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, black);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, black);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, tg);
    glPushMatrix();
    glTranslatef(0.6f, 0.3f, -3.5f);
    glRotatef(35, 0, 1, 0);
    quad(-0.5f, -0.5f, 0.5f, 0.5f, 1);
    glPopMatrix();
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    return case_finish();
}
