/* clause: GL 1.5 §3.8.7-§3.8.8 CLAMP_TO_BORDER and MIRRORED_REPEAT with LINEAR_MIPMAP_LINEAR on a perspective floor (SoA path with mipmaps); /work/probes/texture-sampling/FINDINGS.md §2-§4 */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    tx_persp_setup();
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    tx_upload_random_mips(16, 16, 51);
    tx_wrap(GL_MIRRORED_REPEAT, GL_CLAMP_TO_BORDER);
    GLfloat bc[4] = {0.0f, 0.3f, 1.0f, 1.0f};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bc);
    tx_filter(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_TEXTURE); glTranslatef(-1.5f, -0.5f, 0); glMatrixMode(GL_MODELVIEW);
    tx_floor(3.0f);
    return case_finish();
}
