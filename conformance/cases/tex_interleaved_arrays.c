/* clause: GL 1.1 §2.8 glInterleavedArrays texture formats GL_T2F_V3F, GL_T4F_V4F, GL_T2F_C4UB_V3F, GL_T2F_C3F_V3F, GL_T2F_N3F_V3F (lit), GL_T2F_C4F_N3F_V3F, GL_T4F_C4F_N3F_V4F rendered textured (MODULATE) */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 64);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    tx_new_random_tex(GL_RGBA, 801); glEnable(GL_TEXTURE_2D); glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    GLfloat lp[4] = {0.2f, 0.3f, 1, 0}; glLightfv(GL_LIGHT0, GL_POSITION, lp);
    static const float cx[4] = {0, 1, 1, 0}, cy[4] = {0, 0, 1, 1};
    float buf[4 * 20];
    for (int k = 0; k < 7; k++) {
        float x0 = 1 + (k % 4) * 24, y0 = 1 + (k / 4) * 32;
        GLenum f;
        float *p = buf;
        for (int v = 0; v < 4; v++) {
            float s = 0.013f + cx[v] * 1.1f, t = 0.021f + cy[v] * 0.9f, x = x0 + cx[v] * 22, y = y0 + cy[v] * 30;
            switch (k) {
            case 0: f = GL_T2F_V3F; *p++ = s; *p++ = t; *p++ = x; *p++ = y; *p++ = 0; break;
            case 1: f = GL_T4F_V4F; *p++ = s * 2; *p++ = t * 2; *p++ = 0; *p++ = 2; *p++ = x; *p++ = y; *p++ = 0; *p++ = 1; break;
            case 2: { f = GL_T2F_C4UB_V3F; *p++ = s; *p++ = t; GLubyte c[4] = {(GLubyte)(200 - 50 * v), (GLubyte)(60 * v), 180, 255}; memcpy(p, c, 4); p++; *p++ = x; *p++ = y; *p++ = 0; break; }
            case 3: f = GL_T2F_C3F_V3F; *p++ = s; *p++ = t; *p++ = 0.2f * v; *p++ = 0.9f; *p++ = 0.5f; *p++ = x; *p++ = y; *p++ = 0; break;
            case 4: f = GL_T2F_N3F_V3F; *p++ = s; *p++ = t; *p++ = 0.3f * v - 0.4f; *p++ = 0.2f; *p++ = 1; *p++ = x; *p++ = y; *p++ = 0; break;
            case 5: f = GL_T2F_C4F_N3F_V3F; *p++ = s; *p++ = t; *p++ = 1; *p++ = 0.3f * v; *p++ = 0.2f; *p++ = 0.8f; *p++ = 0; *p++ = 0; *p++ = 1; *p++ = x; *p++ = y; *p++ = 0; break;
            default: f = GL_T4F_C4F_N3F_V4F; *p++ = s; *p++ = t; *p++ = 0; *p++ = 1; *p++ = 0.5f; *p++ = 1; *p++ = 0.25f * v; *p++ = 1; *p++ = 0; *p++ = 0; *p++ = 1; *p++ = x; *p++ = y; *p++ = 0; *p++ = 1; break;
            }
        }
        if (k == 4) { glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); } else { glDisable(GL_LIGHTING); }
        glInterleavedArrays(f, 0, buf);
        glDrawArrays(GL_QUADS, 0, 4);
    }
    printf("texcoord array enabled %d\n", glIsEnabled(GL_TEXTURE_COORD_ARRAY));
    tx_err("end");
    return case_finish();
}
