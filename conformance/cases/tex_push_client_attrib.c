/* clause: GL 1.5 §6.1.14 glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT) saves the client-active texture unit and each unit's texcoord array state; GL_CLIENT_PIXEL_STORE_BIT the unpack state used by glTexImage */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    static const GLfloat tc[8] = {0};
    glClientActiveTexture(GL_TEXTURE2);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY); glTexCoordPointer(3, GL_FLOAT, 12, tc);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glClientActiveTexture(GL_TEXTURE1);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY); glTexCoordPointer(2, GL_SHORT, 0, tc);
    glClientActiveTexture(GL_TEXTURE2);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY); glTexCoordPointer(4, GL_DOUBLE, 0, tc);
    glClientActiveTexture(GL_TEXTURE0);
    glPopClientAttrib();
    GLint v; glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &v); printf("client active 0x%x\n", v);
    for (int u = 0; u < 3; u++) {
        glClientActiveTexture(GL_TEXTURE0 + u);
        GLint s, ty, st; glGetIntegerv(GL_TEXTURE_COORD_ARRAY_SIZE, &s); glGetIntegerv(GL_TEXTURE_COORD_ARRAY_TYPE, &ty); glGetIntegerv(GL_TEXTURE_COORD_ARRAY_STRIDE, &st);
        printf("unit %d: enabled %d size %d type 0x%x stride %d\n", u, glIsEnabled(GL_TEXTURE_COORD_ARRAY), s, ty, st);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1); glPixelStorei(GL_UNPACK_ROW_LENGTH, 3);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8); glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPopClientAttrib();
    GLubyte src[24]; for (int i = 0; i < 24; i++) src[i] = (GLubyte)(i * 10);
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE8, 2, 2, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, src);
    GLubyte b[4]; glPixelStorei(GL_PACK_ALIGNMENT, 1); glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, b);
    printf("luminance texels with row length 3 restored: %u %u %u %u\n", b[0], b[1], b[2], b[3]);
    tx_err("end");
    return case_finish();
}
