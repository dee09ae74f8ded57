/* run: gcc -O1 -o p_fogarray p_fogarray.c -lOSMesa -lGL -lm && LP_NUM_THREADS=0 ./p_fogarray > p_fogarray.out
 * Fog coordinates from glFogCoordPointer arrays (glDrawArrays) vs immediate glFogCoordf: identical images expected,
 * for FOG_COORD and FRAGMENT_DEPTH sources, all modes, smooth and flat shading. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>
#define W 48
int main(void) {
    ctx_open(W, W, GL_UNSIGNED_BYTE);
    float pos[6][4] = {{-0.9f, -0.8f, 0.3f, 1}, {0.9f, -0.7f, -0.5f, 1.5f}, {-0.2f, 0.9f, 0.8f, 0.7f},
                       {0.5f, 0.9f, -0.9f, 2.0f}, {-0.9f, 0.1f, 0.1f, 1.0f}, {0.8f, 0.2f, 0.6f, 1.2f}};
    float fc[6] = {-3.5f, 7.25f, 0.5f, 12.0f, -0.75f, 2.0f}, col[6][4];
    for (int i = 0; i < 6; i++) for (int c = 0; c < 4; c++) col[i][c] = (i * 4 + c + 1) / 25.0f;
    static unsigned char a[W * W * 4], b[W * W * 4];
    glEnable(GL_FOG); glFogf(GL_FOG_START, -1); glFogf(GL_FOG_END, 9); glFogf(GL_FOG_DENSITY, 0.4f);
    float fcol[4] = {0.2f, 0.7f, 0.4f, 1}; glFogfv(GL_FOG_COLOR, fcol);
    int ok = 0, n = 0;
    for (int src = 0; src < 2; src++) for (int m = 0; m < 3; m++) for (int flat = 0; flat < 2; flat++) {
        glFogi(GL_FOG_COORD_SRC, src ? GL_FRAGMENT_DEPTH : GL_FOG_COORD);
        glFogi(GL_FOG_MODE, (GLint[]){GL_LINEAR, GL_EXP, GL_EXP2}[m]);
        glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < 6; i++) { glColor4fv(col[i]); glFogCoordf(fc[i]); glVertex4fv(pos[i]); }
        glEnd();
        glReadPixels(0, 0, W, W, GL_RGBA, GL_UNSIGNED_BYTE, a);
        glClear(GL_COLOR_BUFFER_BIT);
        glEnableClientState(GL_VERTEX_ARRAY); glEnableClientState(GL_COLOR_ARRAY); glEnableClientState(GL_FOG_COORD_ARRAY);
        glVertexPointer(4, GL_FLOAT, 0, pos); glColorPointer(4, GL_FLOAT, 0, col); glFogCoordPointer(GL_FLOAT, 0, fc);
        glDrawArrays(GL_TRIANGLES, 0, 6);
        glDisableClientState(GL_VERTEX_ARRAY); glDisableClientState(GL_COLOR_ARRAY); glDisableClientState(GL_FOG_COORD_ARRAY);
        glReadPixels(0, 0, W, W, GL_RGBA, GL_UNSIGNED_BYTE, b);
        int same = !memcmp(a, b, sizeof a); n++; ok += same;
        printf("src %-14s mode %-6s %-6s immediate vs glFogCoordPointer: %s\n", src ? "FRAGMENT_DEPTH" : "FOG_COORD",
               (const char *[]){"LINEAR", "EXP", "EXP2"}[m], flat ? "FLAT" : "SMOOTH", same ? "identical" : "DIFFERENT");
    }
    printf("%d/%d identical\n", ok, n);
    fflush(stdout); return 0;
}
