/* clause: GL 2.1 §5.2-5.3 120 random primitives (points, lines, strips, loops, triangles, fans, quads, polygons; polygon modes; culling; flat and smooth in selection, smooth in feedback) with vertices partly outside the view volume, under a perspective projection and a random depth range, through GL_SELECT with a random name stack (hit min/max depths) and GL_FEEDBACK with GL_3D_COLOR; docs/mesa-findings.md "flat shading through the clipper" */
#include "case.h"
/* Own helpers (a deterministic xorshift32, feedback and selection dumps). */
static uint32_t sf_seed = 2463534242u;
static uint32_t sf_rand(void) { sf_seed ^= sf_seed << 13; sf_seed ^= sf_seed >> 17; sf_seed ^= sf_seed << 5; return sf_seed; }
static float sf_frand(float a, float b) { return a + (b - a) * (float)(sf_rand() >> 8) * (1.0f / 16777216.0f); }
static GLfloat sf_fb[16384];
static GLuint sf_sb[4096];
static int sf_vsize;
static void sf_feedback(GLenum type) { sf_vsize = type == GL_3D_COLOR ? 7 : 12; glFeedbackBuffer(16384, type, sf_fb); glRenderMode(GL_FEEDBACK); }
static void sf_fb_dump(const char *what, GLint n) {
    printf("%s: %d values\n", what, n);
    for (int i = 0; i < n;) {
        float t = sf_fb[i++];
        int nv = t == GL_POINT_TOKEN ? 1 : t == GL_LINE_TOKEN || t == GL_LINE_RESET_TOKEN ? 2 : t == GL_POLYGON_TOKEN ? (int)sf_fb[i++] : 0;
        printf("  token %.9g\n", t);
        if (!nv) break;
        for (int v = 0; v < nv && i < n; v++) { printf("    v:"); for (int k = 0; k < sf_vsize && i < n; k++) printf(" %.9g", sf_fb[i++]); printf("\n"); }
    }
}
static void sf_sel_dump(const char *what, GLint hits) {
    printf("%s: %d hits\n", what, hits);
    for (int h = 0, i = 0; h < hits && i < 4096; h++) {
        GLuint n = sf_sb[i++], z1 = sf_sb[i++], z2 = sf_sb[i++];
        printf("  names %u zmin 0x%08x zmax 0x%08x :", n, z1, z2);
        for (GLuint k = 0; k < n; k++) printf(" %u", sf_sb[i++]);
        printf("\n");
    }
}
static void sf_err(const char *what) { GLenum e = glGetError(); while (glGetError()) ; printf("%s: error 0x%04x\n", what, e); }
static GLenum modes[] = {GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};
static void prim(void) {
    GLenum m = modes[sf_rand() % 10];
    int n = 1 + sf_rand() % 7;
    /* One texture coordinate per primitive: Mesa's feedback reports each vertex's own
       (ffvertex_prog.c emits TEX0 in feedback mode), fixedgl the current one (docs/mesa-findings.md). */
    float s = sf_frand(-1, 1), t = sf_frand(-1, 1), q = sf_frand(-1, 1);
    glTexCoord4f(s, t, q, 1);
    glBegin(m);
    for (int i = 0; i < n; i++) {
        float r = sf_frand(0, 1), g = sf_frand(0, 1), b = sf_frand(0, 1), a = sf_frand(0, 1);
        glColor4f(r, g, b, a);
        float x = sf_frand(-1.6f, 1.6f), y = sf_frand(-1.6f, 1.6f), z = sf_frand(-4.5f, -0.5f);
        glVertex3f(x, y, z);
    }
    glEnd();
}
int main(int argc, char **argv) {
    case_begin(argc, argv, 48, 40);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-1, 1, -1, 1, 1, 4); glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    for (int round = 0; round < 3; round++) {
        uint32_t seed = sf_seed;
        float n0 = sf_frand(0, 0.4f), f0 = sf_frand(0.6f, 1);
        glDepthRange(n0, f0);
        glShadeModel(sf_rand() % 2 ? GL_FLAT : GL_SMOOTH);
        GLenum pm[] = {GL_FILL, GL_LINE, GL_POINT};
        glPolygonMode(GL_FRONT, pm[sf_rand() % 3]); glPolygonMode(GL_BACK, pm[sf_rand() % 3]);
        if (sf_rand() % 2) { glEnable(GL_CULL_FACE); glCullFace(sf_rand() % 2 ? GL_BACK : GL_FRONT); } else glDisable(GL_CULL_FACE);
        uint32_t state_seed = sf_seed;
        GLint shade; glGetIntegerv(GL_SHADE_MODEL, &shade);
        glSelectBuffer(4096, sf_sb); glRenderMode(GL_SELECT); glInitNames();
        for (int k = 0; k < 40; k++) {
            int op = sf_rand() % 4;
            if (op == 0) glPushName(sf_rand() % 100);
            else if (op == 1) glPopName();
            else if (op == 2) glLoadName(sf_rand() % 100);
            prim();
        }
        GLint hits = glRenderMode(GL_RENDER);
        char b[32]; snprintf(b, sizeof b, "round %d select", round);
        sf_sel_dump(b, hits); sf_err(b);
        sf_seed = state_seed;
        /* Smooth in feedback: flat-shaded clipped polygons leave stale colours in Mesa's clip
           vertices (draw_pipe_clip.c interp() writes no flat attribute). */
        glShadeModel(GL_SMOOTH);
        sf_feedback(GL_3D_COLOR);
        for (int k = 0; k < 40; k++) {
            int op = sf_rand() % 4;
            if (op == 0 || op == 2) (void)sf_rand();
            prim();
        }
        snprintf(b, sizeof b, "round %d feedback", round);
        sf_fb_dump(b, glRenderMode(GL_RENDER)); sf_err(b);
        glShadeModel(shade);
        (void)seed;
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL); glDisable(GL_CULL_FACE);
    for (int k = 0; k < 20; k++) prim();
    return case_finish();
}
