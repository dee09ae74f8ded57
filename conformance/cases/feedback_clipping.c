/* clause: GL 2.1 §5.3, §2.12 feedback after clipping: points outside the volume vanish, lines and polygons crossing planes are clipped with interpolated colour and texture coordinates (Mesa's clipper, generated vertices), polygons wholly outside vanish, near/far planes; docs/mesa-findings.md "Pixel path" §10 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 48);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glTexCoord2f(0.5f, 0.25f);
    px_feedback(GL_3D_COLOR_TEXTURE);
    glBegin(GL_POINTS); glVertex2f(0.5f, 0.5f); glVertex2f(1.5f, 0); glVertex3f(0, 0, 1.5f); glVertex2f(1, 1); glEnd();
    glBegin(GL_LINES); glColor3f(1, 0, 0); glVertex2f(-2, 0.3f); glColor3f(0, 0, 1); glVertex2f(2, -0.3f);
    glColor3f(1, 1, 0); glVertex3f(0.1f, 0.1f, -3); glColor3f(0, 1, 1); glVertex3f(0.2f, 0.2f, 3);
    glVertex2f(3, 3); glVertex2f(4, 2); glEnd();
    glBegin(GL_TRIANGLES); glColor3f(1, 0, 0); glVertex2f(-1.5f, -0.5f); glColor3f(0, 1, 0); glVertex2f(1.5f, -0.5f); glColor3f(0, 0, 1); glVertex2f(0, 1.8f); glEnd();
    glBegin(GL_QUADS); glColor3f(1, 1, 1); glVertex3f(-0.5f, -0.5f, -2); glColor3f(0, 0, 0); glVertex3f(0.5f, -0.5f, 2); glVertex3f(0.5f, 0.5f, 2); glColor3f(1, 0, 1); glVertex3f(-0.5f, 0.5f, -2); glEnd();
    glBegin(GL_TRIANGLES); glVertex2f(2, 2); glVertex2f(3, 2); glVertex2f(2, 3); glEnd();
    px_fb_dump("clipped", glRenderMode(GL_RENDER));
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPerspective(60, 1, 1, 10); glMatrixMode(GL_MODELVIEW);
    px_feedback(GL_4D_COLOR_TEXTURE);
    glBegin(GL_TRIANGLES); glColor3f(1, 0, 0); glVertex3f(-1, -1, -0.5f); glColor3f(0, 1, 0); glVertex3f(1, -1, -5); glColor3f(0, 0, 1); glVertex3f(0, 1, -12); glEnd();
    glBegin(GL_LINES); glVertex3f(0, 0, 2); glVertex3f(0.1f, 0.1f, -4); glEnd();
    px_fb_dump("perspective, near and far planes", glRenderMode(GL_RENDER));
    return case_finish();
}
