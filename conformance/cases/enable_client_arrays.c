/* clause: Mesa's glEnable/glDisable accept the client-array capabilities (GL_VERTEX_ARRAY ... GL_SECONDARY_COLOR_ARRAY) and set them as glEnable/DisableClientState would, without an error; glIsEnabled reads them; arrays enabled this way draw */
#define GL_GLEXT_PROTOTYPES
#include "case.h"
#include <GL/glext.h>
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    GLenum caps[] = {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_INDEX_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_EDGE_FLAG_ARRAY, GL_FOG_COORD_ARRAY, GL_SECONDARY_COLOR_ARRAY};
    const char *n[] = {"VERTEX","NORMAL","COLOR","INDEX","TEXCOORD","EDGE_FLAG","FOG_COORD","SECONDARY"};
    for (int i = 0; i < 8; i++) {
        glEnable(caps[i]); GLenum e1 = glGetError();
        GLboolean a = glIsEnabled(caps[i]); GLenum e2 = glGetError();
        glDisable(caps[i]); GLenum e3 = glGetError();
        GLboolean b = glIsEnabled(caps[i]);
        glEnableClientState(caps[i]); glEnable(caps[i]); glDisable(caps[i]); GLboolean d = glIsEnabled(caps[i]);
        printf("%-10s enable 0x%x isEnabled %d 0x%x disable 0x%x after %d; client-enabled then glDisable: %d\n", n[i], e1, a, e2, e3, b, d);
        glDisableClientState(caps[i]);
    }
    static const GLfloat v[] = {-0.8f, -0.8f, 0.8f, -0.8f, 0.8f, 0.8f, -0.8f, 0.8f};
    static const GLubyte col[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255};
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_VERTEX_ARRAY); glEnable(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, v); glColorPointer(4, GL_UNSIGNED_BYTE, 0, col);
    glDrawArrays(GL_QUADS, 0, 4);
    printf("draw 0x%x\n", glGetError());
    return case_finish();
}
