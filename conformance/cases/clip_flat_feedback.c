/* clause: GL 2.1 §2.14.7, §5.3 flat shading of clipped lines and polygons: draw_pipe_clip.c copies the provoking vertex's colours into a vertex a line clip made, and unclipped vertices keep their own colours in feedback (left, right, near and far planes; lines and strips in feedback, clipped flat triangles, a quad and a polygon drawn; both provoking-vertex conventions, two-sided lighting, smooth for comparison), read back through GL_3D_COLOR feedback and drawn; mesa-behaviour.md §4.1 clipping */
#include "case.h"
#include <math.h>
static GLfloat fb[8192];
static void lines(void) {
    static const GLfloat c[6][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}};
    glBegin(GL_LINES);
    glColor3fv(c[0]); glVertex3f(-1.6f, -0.8f, 0); glColor3fv(c[1]); glVertex3f(0.7f, -0.6f, 0);
    glColor3fv(c[2]); glVertex3f(0.5f, -0.4f, 0); glColor3fv(c[3]); glVertex3f(1.8f, -0.3f, 0);
    glColor3fv(c[4]); glVertex3f(-0.5f, -0.1f, -1.7f); glColor3fv(c[5]); glVertex3f(0.6f, 0.0f, 0.4f);
    glColor3fv(c[1]); glVertex3f(-0.6f, 0.15f, 0.2f); glColor3fv(c[2]); glVertex3f(0.5f, 0.2f, 1.9f);
    glColor3fv(c[3]); glVertex3f(-1.5f, 0.3f, 0); glColor3fv(c[4]); glVertex3f(1.5f, 0.35f, 0);
    glEnd();
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < 6; i++) { glColor3fv(c[i]); glVertex3f(i % 2 ? 1.4f : -1.3f, 0.5f + 0.08f * i, i % 3 ? 0 : 1.5f); }
    glEnd();
}
/* Clipped flat polygons, drawn only: their other clip-made vertices keep stale colours in
 * Mesa's feedback (interp() writes no flat attribute), which no case can rely on. */
static void polys(void) {
    static const GLfloat c[6][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}};
    glBegin(GL_TRIANGLES);
    glColor3fv(c[0]); glVertex3f(-1.5f, -0.95f, 0); glColor3fv(c[1]); glVertex3f(-0.2f, -0.9f, 0); glColor3fv(c[2]); glVertex3f(-0.9f, -0.7f, 0);
    glColor3fv(c[3]); glVertex3f(0.2f, -0.95f, 0); glColor3fv(c[4]); glVertex3f(1.6f, -0.85f, 0.3f); glColor3fv(c[5]); glVertex3f(0.9f, -0.7f, 1.6f);
    glColor3fv(c[5]); glVertex3f(-0.3f, 0.75f, 0); glColor3fv(c[0]); glVertex3f(0.3f, 0.75f, 0); glColor3fv(c[1]); glVertex3f(0.0f, 0.95f, 0);
    glEnd();
    glBegin(GL_QUADS);
    glColor3fv(c[2]); glVertex3f(-1.3f, 0.8f, 0); glColor3fv(c[3]); glVertex3f(-0.5f, 0.8f, -1.4f); glColor3fv(c[4]); glVertex3f(-0.5f, 1.2f, 0); glColor3fv(c[5]); glVertex3f(-1.3f, 0.95f, 0);
    glEnd();
    glBegin(GL_POLYGON);
    for (int i = 0; i < 5; i++) { glColor3fv(c[i]); glVertex3f(0.6f + 0.7f * cosf(i * 1.2566f), 0.85f + 0.3f * sinf(i * 1.2566f), 0.2f * i - 0.3f); }
    glEnd();
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    for (int k = 0; k < 4; k++) {
        glShadeModel(k == 2 ? GL_SMOOTH : GL_FLAT);
        if (k == 3) { glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1); glEnable(GL_COLOR_MATERIAL); glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE); }
        glProvokingVertex(k == 1 ? GL_FIRST_VERTEX_CONVENTION : GL_LAST_VERTEX_CONVENTION);
        glFeedbackBuffer(8192, GL_3D_COLOR, fb); glRenderMode(GL_FEEDBACK);
        lines();
        int n = glRenderMode(GL_RENDER);
        printf("%s %s%s: %d values\n", k == 2 ? "smooth" : "flat", k == 1 ? "first" : "last", k == 3 ? " lit two-sided" : "", n);
        for (int i = 0; i < n;) {
            int tok = (int)fb[i++];
            int nv = tok == GL_POLYGON_TOKEN ? (int)fb[i++] : 2;
            printf("  0x%x:", tok);
            for (int v = 0; v < nv; v++) { printf(" ["); for (int j = 0; j < 7; j++) printf("%s%.9g", j ? " " : "", fb[i++]); printf("]"); }
            printf("\n");
        }
    }
    glDisable(GL_LIGHTING);
    glShadeModel(GL_FLAT); glProvokingVertex(GL_LAST_VERTEX_CONVENTION);
    glLineWidth(2); lines(); polys();
    glTranslatef(0, -0.9f, 0); glProvokingVertex(GL_FIRST_VERTEX_CONVENTION); glLineWidth(1); lines(); polys();
    return case_finish();
}
