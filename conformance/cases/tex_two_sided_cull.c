/* clause: GL 1.5 §2.14.1/§3.8 two-sided lighting with texturing: front and back faces of a rotated textured strip modulate their own lit colours; GL_CULL_FACE removes back faces before texturing */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 32);
    glClearColor(0.1f, 0.2f, 0.3f, 1); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    tx_new_random_tex(GL_RGB, 3501);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE); glEnable(GL_TEXTURE_2D);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    GLfloat fd[4] = {1, 0.6f, 0.3f, 1}, bd[4] = {0.3f, 0.6f, 1, 1};
    glMaterialfv(GL_FRONT, GL_DIFFUSE, fd); glMaterialfv(GL_BACK, GL_DIFFUSE, bd);
    for (int i = 0; i < 2; i++) {
        glViewport(32 * i, 0, 32, 32);
        glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 10);
        glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glTranslatef(0, 0, -3);
        if (i) glEnable(GL_CULL_FACE);
        glBegin(GL_QUAD_STRIP);
        for (int k = 0; k <= 6; k++) {
            float a = -1.4f + 0.47f * k;
            glNormal3f(0, 0, 1);
            glTexCoord2f(k / 6.0f + 0.01f, 0.02f); glVertex3f(1.2f * sinf(a), -1.0f, 1.2f * cosf(a) - 1.0f);
            glTexCoord2f(k / 6.0f + 0.01f, 1.02f); glVertex3f(1.2f * sinf(a), 1.0f, 1.2f * cosf(a) - 1.0f);
        }
        glEnd();
    }
    return case_finish();
}
