/* clause: GL 1.5 §3.10 fog is applied after texturing (texture then colour sum then fog): LINEAR and EXP fog on a textured perspective floor with MODULATE; /work/probes/texenv-fog/FINDINGS.md §3 */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    tx_persp_setup();
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_2D, t);
    tx_upload_random_mips(16, 16, 1501); tx_filter(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE); glEnable(GL_TEXTURE_2D);
    glEnable(GL_FOG);
    GLfloat fc[4] = {0.8f, 0.8f, 0.9f, 1};
    glFogfv(GL_FOG_COLOR, fc);
    glFogi(GL_FOG_MODE, GL_LINEAR); glFogf(GL_FOG_START, 1.5f); glFogf(GL_FOG_END, 20.0f);
    glColor3f(1, 0.9f, 0.7f);
    tx_floor(6.0f);
    glFogi(GL_FOG_MODE, GL_EXP); glFogf(GL_FOG_DENSITY, 0.35f);
    tx_tilted(2.0f);
    return case_finish();
}
