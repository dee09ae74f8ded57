/* clause: GL 2.1 §3.10 fog coordinate = |eye z| per vertex: with a positional light the vertex program's eye position (MAD form) is used, with a directional light the DP4 of modelview row 2; docs/mesa-findings.md "Fog" (ffvertex_prog.c build_fog / get_eye_position_z) */
#include "case.h"
static void sphere_band(float cx, float cz) {
    /* A strip of quads with normals, rotated so that eye z varies in every component. */
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 16; i++) {
        float a = (float)i / 16.0f * 3.14159265f;
        float x = cosf(a), z = sinf(a);
        glNormal3f(x, 0.3f, z);
        glVertex3f(cx + 1.3f * x, -0.9f, cz + 1.3f * z);
        glVertex3f(cx + 1.3f * x, 0.9f, cz + 1.3f * z);
    }
    glEnd();
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 96, 96);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-1, 1, -1, 1, 1.5, 40);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glRotatef(23.0f, 1.0f, 0.4f, 0.2f); glTranslatef(0.1f, -0.2f, -1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glEnable(GL_FOG);
    GLfloat fc[4] = {0.8f, 0.75f, 0.7f, 1.0f};
    glFogfv(GL_FOG_COLOR, fc);
    glFogi(GL_FOG_MODE, GL_EXP); glFogf(GL_FOG_DENSITY, 0.09f);
    GLfloat dir[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    sphere_band(-1.6f, -5.0f);                     /* directional: DP4 eye z */
    GLfloat pos[4] = {1.0f, 2.0f, 1.0f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    sphere_band(1.6f, -7.0f);                      /* positional: MAD eye position */
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    glFogi(GL_FOG_MODE, GL_LINEAR); glFogf(GL_FOG_START, 3.0f); glFogf(GL_FOG_END, 13.0f);
    sphere_band(0.0f, -10.0f);                     /* local viewer */
    return case_finish();
}
