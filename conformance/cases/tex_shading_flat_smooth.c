/* clause: GL 1.5 §2.14.7/§3.8.13 textures modulate flat (provoking-vertex colour) and Gouraud (interpolated) colours alike; lit triangles with a texture in MODULATE and DECAL */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f); glClear(GL_COLOR_BUFFER_BIT);
    tx_new_random_tex(GL_RGBA, 1201); glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glShadeModel(GL_FLAT); tx_colour_quad(1, 1, 31, 31);
    glShadeModel(GL_SMOOTH); tx_colour_quad(33, 1, 63, 31);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_COLOR_MATERIAL);
    GLfloat lp[4] = {0.3f, 0.5f, 1, 0}; glLightfv(GL_LIGHT0, GL_POSITION, lp);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    for (int i = 0; i < 2; i++) {
        glShadeModel(i ? GL_SMOOTH : GL_FLAT);
        glBegin(GL_TRIANGLES);
        glNormal3f(-0.6f, 0.1f, 0.8f); glColor3f(1, 0.3f, 0.2f); glTexCoord2f(0.02f, 0.03f); glVertex2f(1 + 32 * i, 33);
        glNormal3f(0.7f, -0.2f, 0.7f); glColor3f(0.2f, 1, 0.3f); glTexCoord2f(1.02f, 0.03f); glVertex2f(31 + 32 * i, 33);
        glNormal3f(0.1f, 0.8f, 0.6f); glColor3f(0.3f, 0.2f, 1); glTexCoord2f(0.52f, 1.03f); glVertex2f(16 + 32 * i, 63);
        glEnd();
    }
    return case_finish();
}
