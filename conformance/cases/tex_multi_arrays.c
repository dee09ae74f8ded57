/* clause: GL 1.3 §2.8 glClientActiveTexture selects the unit of glTexCoordPointer/GL_TEXTURE_COORD_ARRAY; two units from separate arrays (float 2 and short 3) drawn with glDrawArrays and glDrawElements; the client-active query */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    glActiveTexture(GL_TEXTURE0); tx_new_random_tex(GL_RGB, 701); glEnable(GL_TEXTURE_2D); glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glActiveTexture(GL_TEXTURE1); tx_new_random_tex(GL_LUMINANCE, 702); glEnable(GL_TEXTURE_2D); glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    tx_wrap(GL_MIRRORED_REPEAT, GL_MIRRORED_REPEAT);
    static const GLfloat pos[8] = {1, 1, 31, 1, 31, 31, 1, 31};
    static const GLfloat tc0[8] = {0.01f, 0.02f, 1.01f, 0.02f, 1.01f, 1.02f, 0.01f, 1.02f};
    static const GLshort tc1[12] = {-1, 0, 0, 3, 0, 0, 3, 2, 0, -1, 2, 0};
    glEnableClientState(GL_VERTEX_ARRAY); glVertexPointer(2, GL_FLOAT, 0, pos);
    glClientActiveTexture(GL_TEXTURE0); glEnableClientState(GL_TEXTURE_COORD_ARRAY); glTexCoordPointer(2, GL_FLOAT, 0, tc0);
    glClientActiveTexture(GL_TEXTURE1); glEnableClientState(GL_TEXTURE_COORD_ARRAY); glTexCoordPointer(3, GL_SHORT, 0, tc1);
    GLint ca; glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &ca); printf("client active 0x%x\n", ca);
    GLint sz; glGetIntegerv(GL_TEXTURE_COORD_ARRAY_SIZE, &sz); printf("unit 1 array size %d\n", sz);
    glClientActiveTexture(GL_TEXTURE0); glGetIntegerv(GL_TEXTURE_COORD_ARRAY_SIZE, &sz); printf("unit 0 array size %d\n", sz);
    glDrawArrays(GL_QUADS, 0, 4);
    glTranslatef(32, 0, 0);
    static const GLubyte idx[6] = {0, 1, 2, 0, 2, 3};
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, idx);
    glTranslatef(-32, 32, 0);
    glClientActiveTexture(GL_TEXTURE1); glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glMultiTexCoord2f(GL_TEXTURE1, 0.4f, 0.6f);
    glDrawArrays(GL_QUADS, 0, 4);
    glClientActiveTexture(GL_TEXTURE0 + 8); tx_err("glClientActiveTexture(GL_TEXTURE8)");
    return case_finish();
}
