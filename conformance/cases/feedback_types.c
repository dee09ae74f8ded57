/* clause: GL 2.1 §5.3 glFeedbackBuffer types GL_2D, 3D, 3D_COLOR, 3D_COLOR_TEXTURE, 4D_COLOR_TEXTURE: window coordinates (y up), depth, w (clip w), colours (smooth and flat), the texture coordinates (texture matrix applied) for points, lines and polygons; docs/mesa-findings.md "Pixel path" §10 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 48);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPerspective(50, 64.0 / 48, 1, 20);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glTranslatef(0.1f, -0.2f, -5); glRotatef(20, 1, 0.5f, 0);
    glMatrixMode(GL_TEXTURE); glLoadIdentity(); glTranslatef(0.5f, 0, 0); glScalef(2, 1, 1); glMatrixMode(GL_MODELVIEW);
    GLenum types[] = {GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE};
    const char *tn[] = {"2D", "3D", "3D_COLOR", "3D_COLOR_TEXTURE", "4D_COLOR_TEXTURE"};
    glTexCoord4f(0.1f, 0.2f, 0.3f, 0.9f);
    for (int t = 0; t < 5; t++) {
        px_feedback(types[t]);
        glBegin(GL_POINTS); glColor4f(0.2f, 0.4f, 0.6f, 0.8f); glVertex3f(0.3f, 0.2f, 0.1f); glEnd();
        glBegin(GL_LINES); glColor3f(1, 0, 0); glVertex3f(-1, -1, 0); glColor3f(0, 1, 0); glVertex3f(1, 0.5f, 0.5f); glEnd();
        glBegin(GL_TRIANGLES); glColor3f(0, 0, 1); glVertex3f(-1, 1, 0); glColor3f(1, 1, 0); glVertex3f(0, -1, 1); glColor3f(0, 1, 1); glVertex3f(1, 1, -1); glEnd();
        px_fb_dump(tn[t], glRenderMode(GL_RENDER));
    }
    glShadeModel(GL_FLAT);
    px_feedback(GL_3D_COLOR);
    glBegin(GL_TRIANGLES); glColor3f(0, 0, 1); glVertex3f(-1, 1, 0); glColor3f(1, 1, 0); glVertex3f(0, -1, 1); glColor3f(0, 1, 1); glVertex3f(1, 1, -1); glEnd();
    glBegin(GL_LINES); glColor3f(1, 0, 0); glVertex3f(-1, -1, 0); glColor3f(0, 1, 0); glVertex3f(1, 0.5f, 0.5f); glEnd();
    px_fb_dump("flat 3D_COLOR", glRenderMode(GL_RENDER));
    return case_finish();
}
