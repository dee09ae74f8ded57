/* clause: GL 1.4 §3.8.1 (ARB_depth_texture) DEPTH_COMPONENT, DEPTH_COMPONENT16/24/32 textures: uploads from FLOAT/UNSIGNED_SHORT/UNSIGNED_INT, GL_TEXTURE_DEPTH_SIZE, glGetTexImage(GL_DEPTH_COMPONENT); errors for depth data into colour formats and colour data into depth; /work/probes/texture-sampling/probe_misc.out */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    static const GLenum f[4] = {GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32};
    GLfloat d[16]; GLushort us[16]; GLuint ui[16];
    for (int i = 0; i < 16; i++) { d[i] = -0.1f + i * 0.08f; us[i] = (GLushort)(i * 4099); ui[i] = 0x10000000u * (GLuint)i + 0x00abcdefu * (GLuint)i; }
    GLuint t[4]; glGenTextures(4, t);
    for (int i = 0; i < 4; i++) {
        glBindTexture(GL_TEXTURE_2D, t[i]);
        glTexImage2D(GL_TEXTURE_2D, 0, f[i], 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d);
        tx_print_level(GL_TEXTURE_2D, 0);
        GLfloat b[16]; GLuint bu[16];
        glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, b);
        printf("  float:"); for (int k = 0; k < 16; k += 3) printf(" %.9g", b[k]); printf("\n");
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 2, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, us);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 2, 4, 2, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, ui);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, bu);
        printf("  uint:"); for (int k = 0; k < 16; k += 3) printf(" %08x", bu[k]); printf("\n");
        tx_print_texparam_i("  depth texture mode", GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE);
    }
    tx_err("uploads");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d); tx_err("depth data into RGBA8");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 4, 4, 0, GL_RGBA, GL_FLOAT, d); tx_err("RGBA data into DEPTH_COMPONENT");
    glTexImage3D(GL_TEXTURE_3D, 0, GL_DEPTH_COMPONENT, 2, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d); tx_err("3D depth");
    glTexImage1D(GL_TEXTURE_1D, 0, GL_DEPTH_COMPONENT16, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d); tx_err("1D depth");
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_DEPTH_COMPONENT, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d); tx_err("cube depth");
    return case_finish();
}
