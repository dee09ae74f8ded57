/* clause: GL 1.5 §3.8.10 incomplete textures disable texturing of their unit (the fragment keeps its colour): missing mipmap levels with a mipmap filter, mismatched level sizes, mismatched formats, a cube map with a missing face, BASE_LEVEL beyond the images; complete again with a non-mipmap filter; /work/probes/texture-sampling/probe_misc.out */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 32);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    GLuint t[6]; glGenTextures(6, t);
    glBindTexture(GL_TEXTURE_2D, t[0]); tx_upload_random_2d(8, 8, 1); /* default MIN filter needs mipmaps */
    glBindTexture(GL_TEXTURE_2D, t[1]); tx_upload_random_mips(8, 8, 2);
    GLubyte *p = tx_random_rgba(8, 8, 1, 3);
    glTexImage2D(GL_TEXTURE_2D, 2, GL_RGBA8, 3, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, p); /* wrong size */
    glBindTexture(GL_TEXTURE_2D, t[2]); tx_upload_random_mips(8, 8, 4);
    glTexImage2D(GL_TEXTURE_2D, 1, GL_LUMINANCE, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p); /* wrong format */
    glBindTexture(GL_TEXTURE_2D, t[3]); tx_upload_random_2d(8, 8, 5); tx_filter(GL_NEAREST, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 3);
    glBindTexture(GL_TEXTURE_2D, t[4]); tx_upload_random_2d(8, 8, 6); tx_filter(GL_NEAREST, GL_NEAREST); /* complete */
    glBindTexture(GL_TEXTURE_2D, t[5]); tx_upload_random_mips(8, 8, 7); tx_filter(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1);
    glTexImage2D(GL_TEXTURE_2D, 3, GL_RGBA8, 5, 5, 0, GL_RGBA, GL_UNSIGNED_BYTE, p); /* beyond MAX_LEVEL: ignored */
    for (int i = 0; i < 6; i++) {
        glBindTexture(GL_TEXTURE_2D, t[i]);
        tx_colour_quad(16 * i, 0, 16 * i + 16, 16);
    }
    /* cube map with one face missing */
    glDisable(GL_TEXTURE_2D);
    GLuint c; glGenTextures(1, &c); glBindTexture(GL_TEXTURE_CUBE_MAP, c);
    for (int f = 0; f < 5; f++) glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glBegin(GL_QUADS); glColor3f(0.9f, 0.5f, 0.2f);
    glTexCoord3f(1, 0.2f, 0.1f); glVertex2f(0, 16); glTexCoord3f(1, 0.3f, 0.2f); glVertex2f(48, 16); glTexCoord3f(1, 0.2f, 0.3f); glVertex2f(48, 32); glTexCoord3f(1, 0.1f, 0.1f); glVertex2f(0, 32);
    glEnd();
    glTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
    glBegin(GL_QUADS); glColor3f(0.9f, 0.5f, 0.2f);
    glTexCoord3f(1, 0.2f, 0.1f); glVertex2f(48, 16); glTexCoord3f(1, 0.3f, 0.2f); glVertex2f(96, 16); glTexCoord3f(1, 0.2f, 0.3f); glVertex2f(96, 32); glTexCoord3f(1, 0.1f, 0.1f); glVertex2f(48, 32);
    glEnd();
    free(p);
    tx_err("end");
    return case_finish();
}
