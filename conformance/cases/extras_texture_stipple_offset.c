/* clause: GL 2.1 §3.5.5, §3.5.6, §3.8, §4.1.10 texturing with polygon stipple (draw module), polygon offset, logic op, blend equations and a clip plane: the stipple drops fragments after texturing, offset and clip planes change nothing in the texture coordinates */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    case_window_ortho();
    glClearColor(0.2f, 0.2f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GLubyte tex[8 * 8 * 4];
    for (int i = 0; i < 64; i++) {
        int c = ((i & 7) ^ (i >> 3)) & 1;
        tex[4 * i] = c ? 240 : 30; tex[4 * i + 1] = (GLubyte)(i * 4); tex[4 * i + 2] = c ? 60 : 200; tex[4 * i + 3] = 255;
    }
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    GLubyte pat[128];
    for (int i = 0; i < 128; i++) pat[i] = (GLubyte)(0x0F << ((i >> 2) & 3));
    glPolygonStipple(pat);
    glEnable(GL_POLYGON_STIPPLE);
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES);
    glTexCoord2f(0, 0); glVertex2f(2.3f, 2.2f);
    glTexCoord2f(1.5f, 0); glVertex2f(30.6f, 3.1f);
    glTexCoord2f(0.3f, 1.7f); glVertex2f(12.2f, 30.4f);
    glEnd();
    glDisable(GL_POLYGON_STIPPLE);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2, 4);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(34.2f, 2.3f, 0.2f);
    glTexCoord2f(1, 0); glVertex3f(61.7f, 3.2f, -0.4f);
    glTexCoord2f(1, 1); glVertex3f(60.1f, 30.6f, 0.1f);
    glTexCoord2f(0, 1); glVertex3f(35.3f, 29.7f, 0.5f);
    glEnd();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glRectf(4, 34, 30, 60);
    glDisable(GL_COLOR_LOGIC_OP);
    glClipPlane(GL_CLIP_PLANE3, (GLdouble[4]){1, -1, 0, 10});
    glEnable(GL_CLIP_PLANE3);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
    glBlendFunc(GL_ONE, GL_ONE);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(34.4f, 34.3f);
    glTexCoord2f(2, 0); glVertex2f(61.2f, 34.1f);
    glTexCoord2f(2, 2); glVertex2f(61.6f, 61.2f);
    glTexCoord2f(0, 2); glVertex2f(34.1f, 61.7f);
    glEnd();
    return case_finish();
}
