/* clause: GL 2.1 §3.3.1, §3.4.2, §3.10 fog on smooth points and lines (the antialiasing coverage multiplies the fogged colour's alpha), stippled fogged lines, fog with polygon offset and user clip planes */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 64, 0, 64, 0.5, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.05f, 0.05f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 1);
    glFogf(GL_FOG_END, 12);
    glFogfv(GL_FOG_COLOR, (GLfloat[4]){0.6f, 0.6f, 0.6f, 1});
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_POINT_SMOOTH);
    glPointSize(6);
    glBegin(GL_POINTS);
    for (int i = 0; i < 6; i++) {
        glColor4f(1, 0.2f, 0.1f, 0.9f);
        glVertex3f(5.3f + 10.1f * i, 5.6f, -1 - 2.0f * i);
    }
    glEnd();
    glEnable(GL_LINE_SMOOTH);
    glLineWidth(2.5f);
    glBegin(GL_LINES);
    glColor4f(0.1f, 1, 0.2f, 1); glVertex3f(2.2f, 14.3f, -1); glVertex3f(61.6f, 24.2f, -11);
    glEnd();
    glDisable(GL_LINE_SMOOTH);
    glDisable(GL_BLEND);
    glLineWidth(1);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x33FF);
    glBegin(GL_LINE_STRIP);
    glColor3f(1, 1, 0); glVertex3f(2.3f, 30.4f, -2); glVertex3f(30.6f, 36.1f, -8); glVertex3f(61.1f, 29.7f, -4);
    glEnd();
    glDisable(GL_LINE_STIPPLE);
    glEnable(GL_DEPTH_TEST);
    glClipPlane(GL_CLIP_PLANE0, (GLdouble[4]){-1, 0.3, 0, 50});
    glEnable(GL_CLIP_PLANE0);
    glColor3f(0.2f, 0.4f, 1);
    glBegin(GL_QUADS);
    glVertex3f(3.3f, 40.2f, -3); glVertex3f(60.6f, 40.6f, -3); glVertex3f(60.2f, 62.1f, -9); glVertex3f(3.8f, 61.4f, -9);
    glEnd();
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1, -2);
    glColor3f(1, 0.5f, 0.2f);
    glBegin(GL_TRIANGLES);
    glVertex3f(10.3f, 42.2f, -3); glVertex3f(50.6f, 44.1f, -3); glVertex3f(30.2f, 61.6f, -9);
    glEnd();
    return case_finish();
}
