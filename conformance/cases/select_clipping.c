/* clause: GL 2.1 §5.2 selection after clipping and culling: primitives partly inside hit with the depths of their clipped parts, wholly clipped or culled ones do not, polygon modes LINE/POINT, points on the volume's edge, vertex arrays and glRasterPos (a valid position hits); docs/mesa-findings.md "Pixel path" §11 */
#include "pixel.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 32, 32);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    px_select(); glPushName(0);
    glLoadName(1); glBegin(GL_TRIANGLES); glVertex3f(-0.5f, -0.5f, -2); glVertex3f(0.5f, -0.5f, 2); glVertex3f(0, 0.5f, 0.5f); glEnd();
    glLoadName(2); glBegin(GL_TRIANGLES); glVertex3f(1.5f, 0, 0); glVertex3f(2.5f, 0, 0); glVertex3f(2, 1, 0); glEnd();
    glLoadName(3); glBegin(GL_LINES); glVertex3f(-2, 0, -0.9f); glVertex3f(2, 0, 0.9f); glEnd();
    glLoadName(4); glBegin(GL_POINTS); glVertex3f(1, 1, 1); glVertex3f(-1, -1, -1); glEnd();
    glLoadName(5); glBegin(GL_POINTS); glVertex3f(1.0001f, 0, 0); glEnd();
    glEnable(GL_CULL_FACE);
    glLoadName(6); glBegin(GL_TRIANGLES); glVertex3f(-0.5f, -0.5f, 0); glVertex3f(0, 0.5f, 0); glVertex3f(0.5f, -0.5f, 0); glEnd();
    glDisable(GL_CULL_FACE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glLoadName(7); glBegin(GL_QUADS); glVertex3f(-0.9f, -0.9f, 0.1f); glVertex3f(0.9f, -0.9f, 0.2f); glVertex3f(0.9f, 0.9f, 0.3f); glVertex3f(-0.9f, 0.9f, 0.4f); glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glLoadName(8); glBegin(GL_TRIANGLES); glVertex3f(-3, -3, 0.5f); glVertex3f(0.2f, 0.2f, -0.5f); glVertex3f(3, -3, 0.5f); glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    static const GLfloat v[] = {-0.2f, -0.2f, 0.3f, 0.2f, -0.2f, 0.3f, 0, 0.2f, -0.6f};
    glEnableClientState(GL_VERTEX_ARRAY); glVertexPointer(3, GL_FLOAT, 0, v);
    glLoadName(9); glDrawArrays(GL_TRIANGLES, 0, 3); glDisableClientState(GL_VERTEX_ARRAY);
    glLoadName(10); glRasterPos3f(0.5f, 0.5f, 0.25f);
    glLoadName(11); glRasterPos3f(1.5f, 0.5f, 0.25f); glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80");
    glLoadName(12); glWindowPos3f(3, 3, 0.7f);
    glLoadName(13); glRasterPos3f(0, 0, 0); glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80"); glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, "abcd");
    px_sel_dump("clipping, culling, polygon modes, arrays, raster positions", glRenderMode(GL_RENDER));
    return case_finish();
}
