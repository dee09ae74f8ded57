/* clause: ARB/NV_texture_rectangle (exposed by llvmpipe in a GL 1.x context): GL_TEXTURE_RECTANGLE_ARB can be enabled and bound, takes an NPOT image, samples with unnormalized coordinates (CLAMP_TO_EDGE, NEAREST and LINEAR) */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT);
    GLuint t; glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_RECTANGLE_ARB, t); tx_err("bind rectangle");
    GLubyte *p = tx_random_rgba(6, 5, 1, 2301);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA8, 6, 5, 0, GL_RGBA, GL_UNSIGNED_BYTE, p); tx_err("image");
    free(p);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_RECTANGLE_ARB); tx_err("enable rectangle");
    tx_quad(1, 1, 31, 31, -0.7f, -0.4f, 6.9f, 5.3f);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    tx_quad(33, 1, 63, 31, -0.7f, -0.4f, 6.9f, 5.3f);
    printf("enabled %d\n", glIsEnabled(GL_TEXTURE_RECTANGLE_ARB));
    return case_finish();
}
