/* clause: GL 1.3 §3.8.6 cube maps: face selection by the major axis of (s,t,r), face coordinates, NEAREST (left) and LINEAR (right, seams clamp to edge), six faces of distinct random texels; /work/probes/texture-sampling/FINDINGS.md §6 */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GLuint t; glGenTextures(1, &t); glBindTexture(GL_TEXTURE_CUBE_MAP, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int f = 0; f < 6; f++) { GLubyte *p = tx_random_rgba(4, 4, 1, 151 + f); glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, p); free(p); }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST); glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_CUBE_MAP);
    case_window_ortho();
    for (int half = 0; half < 2; half++) {
        if (half) { glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR); glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR); }
        for (int j = 0; j < 6; j++) {
            float x0 = half * 32 + 1, y0 = j * 10 + 2;
            /* sweep the direction across two faces per strip */
            static const float d[6][2][3] = {{{1, -0.9f, 0.8f}, {1, 0.9f, -0.8f}}, {{-1, 0.7f, -0.9f}, {-1, -0.8f, 0.9f}},
                                              {{0.8f, 1, -0.9f}, {-0.7f, 1, 0.9f}}, {{0.9f, -1, 0.7f}, {-0.9f, -1, -0.6f}},
                                              {{-0.9f, 0.8f, 1}, {1.4f, -0.6f, 1}}, {{0.8f, 0.9f, -1}, {-1.3f, -0.7f, -1}}};
            glBegin(GL_QUADS);
            glTexCoord3fv(d[j][0]); glVertex2f(x0, y0);
            glTexCoord3fv(d[j][1]); glVertex2f(x0 + 30, y0);
            glTexCoord3f(d[j][1][0] * 1.1f, d[j][1][1] * 0.9f + 0.05f, d[j][1][2] * 1.05f); glVertex2f(x0 + 30, y0 + 9);
            glTexCoord3f(d[j][0][0] * 1.1f, d[j][0][1] * 0.9f + 0.05f, d[j][0][2] * 1.05f); glVertex2f(x0, y0 + 9);
            glEnd();
        }
    }
    tx_print_level(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0);
    GLint m; glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, &m); printf("max cube size %d\n", m);
    GLint b; glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, &b); printf("binding %d\n", b);
    return case_finish();
}
