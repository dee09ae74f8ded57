/* clause: GL 1.5 §3.8.8 GL_TEXTURE_MIN_LOD 1.3 and GL_TEXTURE_MAX_LOD 2.6 on a perspective floor of per-level colours (left: NEAREST_MIPMAP_NEAREST) and random mipmaps (right: LINEAR_MIPMAP_LINEAR); /work/probes/texture-sampling/FINDINGS.md §3-§4, probe_lod.out */
#include "tex.h"
static void setup(void) { glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 1.3f); glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 2.6f); }
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GLuint t[2]; glGenTextures(2, t);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    for (int i = 0; i < 2; i++) {
        glViewport(32 * i, 0, 32, 32);
        tx_persp_setup();
        glBindTexture(GL_TEXTURE_2D, t[i]);
        if (i == 0) { tx_upload_level_colours(32, 32); tx_filter(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST); }
        else { tx_upload_random_mips(32, 32, 3); tx_filter(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR); }
        setup();
        tx_floor(4.0f);
        glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 0.0f);
    }
    tx_err("end");
    return case_finish();
}
