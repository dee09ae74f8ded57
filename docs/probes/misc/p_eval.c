/* Evaluators (GL 2.1 §5.1) on Mesa 22.3.6: evaluated vertices read back through feedback
 * (GL_4D_COLOR_TEXTURE: window x y z w, colour, texture coordinates), errors, glGetMap, the
 * grid, display lists, and the current attributes after evaluation. */
#include "pr.h"
static GLfloat fb[8192];
static void fbegin(void) { glFeedbackBuffer(8192, GL_4D_COLOR_TEXTURE, fb); glRenderMode(GL_FEEDBACK); }
static void fend(const char *tag) {
    int n = glRenderMode(GL_RENDER);
    printf("%s: %d values\n", tag, n);
    for (int i = 0; i < n;) {
        int tok = (int)fb[i++];
        int nv = tok == GL_POINT_TOKEN ? 1 : tok == GL_LINE_TOKEN || tok == GL_LINE_RESET_TOKEN ? 2 : tok == GL_POLYGON_TOKEN ? (int)fb[i++] : 0;
        printf("  0x%x:", tok);
        for (int v = 0; v < nv; v++) {
            printf(" [");
            for (int k = 0; k < 12; k++) printf("%s%.9g", k ? " " : "", fb[i++]);
            printf("]");
        }
        printf("\n");
        if (!nv) break;
    }
}
static void cur(const char *tag) {
    GLfloat c[4], n[3], t[4];
    glGetFloatv(GL_CURRENT_COLOR, c); glGetFloatv(GL_CURRENT_NORMAL, n); glGetFloatv(GL_CURRENT_TEXTURE_COORDS, t);
    printf("%s: colour %g %g %g %g normal %g %g %g texcoord %g %g %g %g\n", tag, c[0], c[1], c[2], c[3], n[0], n[1], n[2], t[0], t[1], t[2], t[3]);
}
static void getmap(GLenum target) {
    GLfloat f[256]; GLdouble d[256]; GLint iv[256];
    GLint ord[2] = {0, 0}; glGetMapiv(target, GL_ORDER, ord);
    int two = target >= GL_MAP2_COLOR_4;
    int comps = 0;
    switch (target & 0xF) { case 0: comps = 4; break; case 1: comps = 1; break; case 2: comps = 3; break; case 3: comps = 1; break; case 4: comps = 2; break; case 5: comps = 3; break; case 6: comps = 4; break; case 7: comps = 3; break; case 8: comps = 4; break; }
    int n = comps * ord[0] * (two ? ord[1] : 1);
    glGetMapfv(target, GL_COEFF, f); glGetMapdv(target, GL_COEFF, d); glGetMapiv(target, GL_COEFF, iv);
    printf("map 0x%04x order %d %d:", target, ord[0], two ? ord[1] : 0);
    for (int i = 0; i < n && i < 24; i++) printf(" %.9g/%.17g/%d", f[i], d[i], iv[i]);
    glGetMapfv(target, GL_DOMAIN, f); glGetMapiv(target, GL_DOMAIN, iv); glGetMapdv(target, GL_DOMAIN, d);
    printf(" | domain %g %g %g %g / %d %d %d %d / %.17g %.17g\n", f[0], f[1], two ? f[2] : 0, two ? f[3] : 0, iv[0], iv[1], two ? iv[2] : 0, two ? iv[3] : 0, d[0], d[1]);
}
int main(void) {
    ctx_open(64, 64);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-2, 2, -2, 2, -10, 10); glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    /* defaults */
    GLenum t1[] = {GL_MAP1_COLOR_4, GL_MAP1_INDEX, GL_MAP1_NORMAL, GL_MAP1_TEXTURE_COORD_1, GL_MAP1_TEXTURE_COORD_2, GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_4, GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4};
    for (int k = 0; k < 9; k++) { getmap(t1[k]); getmap(t1[k] + 0x20); }
    GLfloat gd[4]; GLint gs[2];
    glGetFloatv(GL_MAP1_GRID_DOMAIN, gd); glGetIntegerv(GL_MAP1_GRID_SEGMENTS, gs); printf("grid1 %g %g %d\n", gd[0], gd[1], gs[0]);
    glGetFloatv(GL_MAP2_GRID_DOMAIN, gd); glGetIntegerv(GL_MAP2_GRID_SEGMENTS, gs); printf("grid2 %g %g %g %g %d %d\n", gd[0], gd[1], gd[2], gd[3], gs[0], gs[1]);
    GLint meo; glGetIntegerv(GL_MAX_EVAL_ORDER, &meo); printf("max eval order %d\n", meo);
    err("defaults");
    /* default grid: EvalMesh with MapGrid du never set */
    glEnable(GL_MAP1_VERTEX_3);
    fbegin(); glEvalMesh1(GL_POINT, 0, 2); fend("default grid mesh1 points, default vertex map");
    fbegin(); glEvalPoint1(0); glEvalPoint1(1); fend("default grid evalpoint1");
    /* a cubic curve with awkward coefficients */
    GLfloat cp[4][3] = {{-1.5f, -1.3f, 0.1f}, {-0.3333333f, 1.7f, -0.7f}, {0.6f, -1.9f, 0.3f}, {1.7f, 1.1f, -0.2f}};
    glMap1f(GL_MAP1_VERTEX_3, 0.1f, 0.9f, 3, 4, &cp[0][0]);
    fbegin(); glBegin(GL_POINTS); for (int i = 0; i <= 10; i++) glEvalCoord1f(0.1f + i * 0.08f); glEnd(); fend("cubic vertex3 evalcoord1f");
    glMapGrid1f(7, 0.13f, 0.87f);
    fbegin(); glEvalMesh1(GL_POINT, 0, 7); fend("cubic mesh1 points (accumulated u)");
    fbegin(); glBegin(GL_POINTS); for (int i = 0; i <= 7; i++) glEvalPoint1(i); glEnd(); fend("cubic evalpoint1 (i*du+u1)");
    fbegin(); glEvalMesh1(GL_LINE, 2, 5); fend("cubic mesh1 line 2..5");
    fbegin(); glEvalMesh1(GL_LINE, 5, 2); fend("cubic mesh1 line 5..2");
    /* vertex4 + colour + normal + texture coordinates with lighting off */
    GLfloat cp4[3][4] = {{-1, -1, 0, 1}, {0, 2, 0.5f, 2}, {1, -1, 0, 0.5f}};
    glMap1f(GL_MAP1_VERTEX_4, 0, 1, 4, 3, &cp4[0][0]);
    GLfloat col[3][4] = {{1, 0, 0, 1}, {0, 1, 0, 0.5f}, {0, 0, 1, 0}};
    glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 3, &col[0][0]);
    GLfloat tc[3][4] = {{0, 0, 0, 1}, {0.5f, 1, 0.25f, 1}, {1, 0, 0.5f, 2}};
    glMap1f(GL_MAP1_TEXTURE_COORD_2, 0, 1, 4, 3, &tc[0][0]);
    glMap1f(GL_MAP1_TEXTURE_COORD_4, 0, 1, 4, 3, &tc[0][0]);
    glEnable(GL_MAP1_VERTEX_4); glEnable(GL_MAP1_COLOR_4); glEnable(GL_MAP1_TEXTURE_COORD_2);
    glColor4f(0.2f, 0.3f, 0.4f, 0.5f); glTexCoord4f(7, 8, 9, 10); glNormal3f(0.1f, 0.2f, 0.3f);
    fbegin(); glBegin(GL_POINTS); glEvalCoord1f(0.3f); glVertex2f(0, 0); glEvalCoord1f(0.7f); glEnd(); fend("vertex4 (over vertex3) colour texcoord2");
    cur("current after");
    glEnable(GL_MAP1_TEXTURE_COORD_4);
    fbegin(); glBegin(GL_POINTS); glEvalCoord1f(0.3f); glEnd(); fend("texcoord4 over texcoord2");
    glDisable(GL_MAP1_TEXTURE_COORD_4); glDisable(GL_MAP1_TEXTURE_COORD_2);
    GLfloat tc1[2] = {0.25f, 0.75f};
    glMap1f(GL_MAP1_TEXTURE_COORD_1, 0, 1, 1, 2, tc1); glEnable(GL_MAP1_TEXTURE_COORD_1);
    fbegin(); glBegin(GL_POINTS); glEvalCoord1f(0.5f); glEnd(); fend("texcoord1 (current texcoord 7 8 9 10)");
    glDisable(GL_MAP1_TEXTURE_COORD_1);
    glMap1f(GL_MAP1_TEXTURE_COORD_3, 0, 1, 4, 3, &tc[0][0]); glEnable(GL_MAP1_TEXTURE_COORD_3);
    fbegin(); glBegin(GL_POINTS); glEvalCoord1f(0.5f); glEnd(); fend("texcoord3");
    glDisable(GL_MAP1_TEXTURE_COORD_3);
    /* evalcoord outside Begin/End */
    fbegin(); glEvalCoord1f(0.5f); fend("evalcoord outside begin");
    cur("current after evalcoord outside begin");
    /* normal map with lighting: the evaluated normal lights the vertex */
    GLfloat nm[2][3] = {{0, 0, 1}, {1, 0, 0}};
    glMap1f(GL_MAP1_NORMAL, 0, 1, 3, 2, &nm[0][0]); glEnable(GL_MAP1_NORMAL);
    glDisable(GL_MAP1_COLOR_4);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    fbegin(); glBegin(GL_POINTS); glEvalCoord1f(0.0f); glEvalCoord1f(0.5f); glEvalCoord1f(1.0f); glEnd(); fend("normal map lit");
    glDisable(GL_LIGHTING); glDisable(GL_MAP1_NORMAL);
    cur("current after normal map");
    /* colour material driven by the colour map */
    glEnable(GL_MAP1_COLOR_4); glEnable(GL_LIGHTING); glEnable(GL_COLOR_MATERIAL);
    fbegin(); glBegin(GL_POINTS); glEvalCoord1f(0.0f); glEvalCoord1f(0.5f); glEnd(); fend("colour material from colour map");
    GLfloat md[4]; glGetMaterialfv(GL_FRONT, GL_DIFFUSE, md); printf("material diffuse after %g %g %g %g\n", md[0], md[1], md[2], md[3]);
    glDisable(GL_COLOR_MATERIAL); glDisable(GL_LIGHTING); glDisable(GL_MAP1_COLOR_4);
    glDisable(GL_MAP1_VERTEX_4);
    /* a 2D surface (bicubic) with AUTO_NORMAL, vertex3 */
    GLfloat sp[4][3][3];
    for (int i = 0; i < 4; i++) for (int j = 0; j < 3; j++) { sp[i][j][0] = -1.5f + i * 0.9f + j * 0.1f; sp[i][j][1] = -1.2f + j * 1.1f + i * 0.07f; sp[i][j][2] = ((i * 7 + j * 3) % 5) * 0.3f - 0.6f; }
    glMap2f(GL_MAP2_VERTEX_3, 0.2f, 1.2f, 9, 4, -0.5f, 0.5f, 3, 3, &sp[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    fbegin(); glBegin(GL_POINTS); glEvalCoord2f(0.45f, -0.2f); glEvalCoord2f(1.0f, 0.3f); glEnd(); fend("surface 4x3 horner");
    glEnable(GL_AUTO_NORMAL); glEnable(GL_LIGHTING);
    fbegin(); glBegin(GL_POINTS); glEvalCoord2f(0.45f, -0.2f); glEvalCoord2f(1.0f, 0.3f); glEnd(); fend("surface 4x3 auto normal (de Casteljau) lit");
    glDisable(GL_LIGHTING); cur("current after auto normal");
    glMapGrid2f(3, 0.2f, 1.2f, 2, -0.5f, 0.5f);
    fbegin(); glEvalMesh2(GL_FILL, 0, 3, 0, 2); fend("surface mesh2 fill");
    fbegin(); glEvalMesh2(GL_LINE, 1, 2, 0, 1); fend("surface mesh2 line");
    fbegin(); glEvalMesh2(GL_POINT, 0, 1, 1, 2); fend("surface mesh2 point");
    fbegin(); glBegin(GL_POINTS); glEvalPoint2(1, 1); glEvalPoint2(3, 2); glEnd(); fend("evalpoint2");
    /* other orders: 2x2 (bilinear), 2x5, 5x2, 3x3, 1x4, 4x1, with autonormal */
    int ords[][2] = {{2, 2}, {2, 5}, {5, 2}, {3, 3}, {1, 4}, {4, 1}, {6, 4}, {4, 6}};
    static GLfloat big[8][8][4];
    for (int i = 0; i < 8; i++) for (int j = 0; j < 8; j++) { big[i][j][0] = i * 0.4f - 1.3f + j * 0.05f; big[i][j][1] = j * 0.3f - 1.1f - i * 0.02f; big[i][j][2] = ((i * 5 + j * 11) % 7) * 0.2f - 0.5f; big[i][j][3] = 1.0f + ((i + 2 * j) % 3) * 0.25f; }
    glEnable(GL_LIGHTING);
    for (int o = 0; o < 8; o++) {
        glMap2f(GL_MAP2_VERTEX_3, 0, 1, 32, ords[o][0], 0, 1, 4, ords[o][1], &big[0][0][0]);
        char tag[64]; sprintf(tag, "autonormal vertex3 %dx%d", ords[o][0], ords[o][1]);
        fbegin(); glBegin(GL_POINTS); glEvalCoord2f(0.3f, 0.6f); glEvalCoord2f(0.85f, 0.15f); glEnd(); fend(tag);
    }
    glDisable(GL_MAP2_VERTEX_3); glEnable(GL_MAP2_VERTEX_4);
    for (int o = 0; o < 8; o++) {
        glMap2f(GL_MAP2_VERTEX_4, 0, 1, 32, ords[o][0], 0, 1, 4, ords[o][1], &big[0][0][0]);
        char tag[64]; sprintf(tag, "autonormal vertex4 %dx%d", ords[o][0], ords[o][1]);
        fbegin(); glBegin(GL_POINTS); glEvalCoord2f(0.3f, 0.6f); glEvalCoord2f(0.85f, 0.15f); glEnd(); fend(tag);
    }
    glDisable(GL_AUTO_NORMAL);
    for (int o = 0; o < 8; o++) {
        glMap2f(GL_MAP2_VERTEX_4, 0, 1, 32, ords[o][0], 0, 1, 4, ords[o][1], &big[0][0][0]);
        char tag[64]; sprintf(tag, "horner vertex4 %dx%d", ords[o][0], ords[o][1]);
        fbegin(); glBegin(GL_POINTS); glEvalCoord2f(0.3f, 0.6f); glEvalCoord2f(0.85f, 0.15f); glEnd(); fend(tag);
    }
    glDisable(GL_LIGHTING); glDisable(GL_MAP2_VERTEX_4);
    /* map2 colour/normal/texcoord */
    glEnable(GL_MAP2_VERTEX_3);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 32, 3, 0, 1, 4, 3, &big[0][0][0]);
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 32, 2, 0, 1, 4, 3, &big[0][0][0]); glEnable(GL_MAP2_COLOR_4);
    glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 1, 32, 3, 0, 1, 4, 2, &big[0][0][0]); glEnable(GL_MAP2_TEXTURE_COORD_2);
    fbegin(); glBegin(GL_POINTS); glEvalCoord2f(0.3f, 0.6f); glEnd(); fend("map2 colour + texcoord2");
    glMap2f(GL_MAP2_NORMAL, 0, 1, 32, 2, 0, 1, 4, 2, &big[0][0][0]); glEnable(GL_MAP2_NORMAL); glEnable(GL_LIGHTING);
    fbegin(); glBegin(GL_POINTS); glEvalCoord2f(0.3f, 0.6f); glEnd(); fend("map2 normal lit (colour map on, no colour material)");
    glEnable(GL_AUTO_NORMAL);
    fbegin(); glBegin(GL_POINTS); glEvalCoord2f(0.3f, 0.6f); glEnd(); fend("map2 normal + auto normal lit");
    glDisable(GL_AUTO_NORMAL); glDisable(GL_LIGHTING); glDisable(GL_MAP2_NORMAL); glDisable(GL_MAP2_COLOR_4); glDisable(GL_MAP2_TEXTURE_COORD_2);
    /* map2 index only, map1 index */
    GLfloat ix[2] = {3, 9}; glMap1f(GL_MAP1_INDEX, 0, 1, 1, 2, ix); glEnable(GL_MAP1_INDEX);
    err("index map"); glDisable(GL_MAP1_INDEX);
    /* doubles */
    GLdouble dcp[3][3] = {{-1.0000001, 0.3, 0.1}, {0.1234567891, 1.3, 0}, {1, -0.7, 0.2}};
    glMap1d(GL_MAP1_VERTEX_3, 0.1, 0.7000001, 3, 3, &dcp[0][0]);
    getmap(GL_MAP1_VERTEX_3);
    fbegin(); glBegin(GL_POINTS); glEvalCoord1d(0.4); glEvalCoord1dv((GLdouble[]){0.55}); glEvalCoord1fv((GLfloat[]){0.65f}); glEnd(); fend("map1d");
    glMapGrid1d(3, 0.1, 0.7); glGetFloatv(GL_MAP1_GRID_DOMAIN, gd); glGetIntegerv(GL_MAP1_GRID_SEGMENTS, gs); printf("grid1d %g %g %d\n", gd[0], gd[1], gs[0]);
    GLdouble dsp[2][2][3] = {{{-1, -1, 0}, {-1, 1, 0.5}}, {{1, -1, 0.25}, {1, 1, 0}}};
    glMap2d(GL_MAP2_VERTEX_3, 0, 2, 6, 2, 0, 2, 3, 2, &dsp[0][0][0]);
    getmap(GL_MAP2_VERTEX_3);
    fbegin(); glBegin(GL_POINTS); glEvalCoord2d(0.5, 1.5); glEvalCoord2dv((GLdouble[]){1.0, 0.25}); glEvalCoord2fv((GLfloat[]){0.75f, 0.125f}); glEnd(); fend("map2d");
    glMapGrid2d(2, 0, 2, 2, 0, 2);
    glGetFloatv(GL_MAP2_GRID_DOMAIN, gd); glGetIntegerv(GL_MAP2_GRID_SEGMENTS, gs); printf("grid2d %g %g %g %g %d %d\n", gd[0], gd[1], gd[2], gd[3], gs[0], gs[1]);
    /* getmap integer rounding */
    GLfloat r5[4][3] = {{0.5f, 1.5f, -0.5f}, {2.5f, -1.5f, 2.4999f}, {1e10f, -1e10f, 0.49999997f}, {3, 4, 5}};
    glMap1f(GL_MAP1_VERTEX_3, -0.5f, 2.5f, 3, 4, &r5[0][0]);
    getmap(GL_MAP1_VERTEX_3);
    /* errors */
    glMap1f(GL_MAP1_VERTEX_3, 1, 1, 3, 4, &r5[0][0]); err("glMap1f u1 == u2");
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 0, &r5[0][0]); err("glMap1f order 0");
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 31, &r5[0][0]); err("glMap1f order 31");
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, NULL); err("glMap1f NULL points");
    glMap1f(0x1234, 0, 1, 3, 4, &r5[0][0]); err("glMap1f bad target");
    glMap1f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, &r5[0][0]); err("glMap1f with a MAP2 target");
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 4, &r5[0][0]); err("glMap1f stride 2");
    glMap1f(0x1234, 1, 1, 2, 0, NULL); err("glMap1f everything wrong");
    glMap1f(0x1234, 0, 1, 2, 4, &r5[0][0]); err("glMap1f bad target and stride");
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 1, 1, 3, 2, &r5[0][0]); err("glMap2f v1 == v2");
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 3, 31, &r5[0][0]); err("glMap2f vorder 31");
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 2, 2, 0, 1, 3, 2, &r5[0][0]); err("glMap2f ustride 2");
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 2, 2, &r5[0][0]); err("glMap2f vstride 2");
    glMap2f(GL_MAP1_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, &r5[0][0]); err("glMap2f with a MAP1 target");
    glMapGrid1f(0, 0, 1); err("glMapGrid1f(0)");
    glMapGrid2f(1, 0, 1, 0, 0, 1); err("glMapGrid2f(vn 0)");
    glMapGrid2f(-1, 0, 1, -1, 0, 1); err("glMapGrid2f(-1, -1)");
    glMapGrid1f(4, 1, 1); err("glMapGrid1f(4, 1, 1)");
    glEvalMesh1(GL_FILL, 0, 1); err("glEvalMesh1(GL_FILL)");
    glEvalMesh2(GL_POLYGON, 0, 1, 0, 1); err("glEvalMesh2(bad)");
    glDisable(GL_MAP1_VERTEX_3); glDisable(GL_MAP1_VERTEX_4);
    glEvalMesh1(0x1234, 0, 1); err("glEvalMesh1(bad) with the vertex maps off");
    GLfloat g9[4] = {9, 9, 9, 9};
    glGetMapfv(0x1234, GL_COEFF, g9); err("glGetMapfv(bad target)");
    glGetMapfv(GL_MAP1_VERTEX_3, 0x1234, g9); err("glGetMapfv(bad query)");
    glGetMapfv(0x1234, 0x1234, g9); err("glGetMapfv(bad, bad)");
    printf("outputs unchanged: %d\n", g9[0] == 9);
    /* display lists: control points copied at compile time; EvalMesh in GL_COMPILE_AND_EXECUTE */
    GLfloat lp[2][3] = {{-1, -1, 0}, {1, 1, 0}};
    glNewList(1, GL_COMPILE); glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, &lp[0][0]); glEndList();
    lp[1][0] = 0.5f;
    glCallList(1); getmap(GL_MAP1_VERTEX_3);
    GLfloat lp2[3][5] = {{-1, -1, 0, 9, 9}, {0, 1, 0, 9, 9}, {1, -1, 0, 9, 9}};
    glNewList(2, GL_COMPILE); glMap1f(GL_MAP1_VERTEX_3, 0, 1, 5, 3, &lp2[0][0]); glEndList();
    glCallList(2); getmap(GL_MAP1_VERTEX_3);
    glNewList(3, GL_COMPILE); glMap1f(0x1234, 0, 1, 3, 2, &lp[0][0]); glEndList(); err("compile glMap1f(bad target)");
    glCallList(3); err("call list with glMap1f(bad target)");
    glNewList(4, GL_COMPILE); glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 2, &lp[0][0]); glEndList(); err("compile glMap1f(stride 2)");
    glCallList(4); err("call list with glMap1f(stride 2)"); getmap(GL_MAP1_VERTEX_3);
    glNewList(5, GL_COMPILE); glMap2f(GL_MAP2_VERTEX_3, 0, 1, 9, 2, 0, 1, 3, 3, &sp[0][0][0]); glEndList();
    glCallList(5); getmap(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP1_VERTEX_3); glMapGrid1f(2, 0, 1);
    glNewList(6, GL_COMPILE_AND_EXECUTE); fbegin(); glEvalMesh1(GL_POINT, 0, 2); fend("EvalMesh1 in compile-and-execute"); glEndList();
    fbegin(); glCallList(6); fend("calling that list");
    glNewList(7, GL_COMPILE); glEvalMesh1(GL_POINT, 0, 1); glEvalPoint1(2); glBegin(GL_POINTS); glEvalCoord1f(0.25f); glEnd(); glEndList();
    glMapGrid1f(4, 0, 1);
    fbegin(); glCallList(7); fend("list with EvalMesh1, EvalPoint1, EvalCoord1f run after glMapGrid1f(4)");
    glBegin(GL_POINTS); glMapGrid1f(2, 0, 1); glEnd(); err("glMapGrid1f inside Begin/End");
    glGetFloatv(GL_MAP1_GRID_DOMAIN, gd); glGetIntegerv(GL_MAP1_GRID_SEGMENTS, gs); printf("grid1 %g %g %d\n", gd[0], gd[1], gs[0]);
    /* push/pop GL_EVAL_BIT */
    glPushAttrib(GL_EVAL_BIT); glDisable(GL_MAP1_VERTEX_3); glEnable(GL_AUTO_NORMAL); glMapGrid1f(9, 2, 3); glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, &lp[0][0]);
    glPopAttrib();
    glGetFloatv(GL_MAP1_GRID_DOMAIN, gd); glGetIntegerv(GL_MAP1_GRID_SEGMENTS, gs);
    printf("after pop: map1 vertex3 %d auto normal %d grid1 %g %g %d\n", glIsEnabled(GL_MAP1_VERTEX_3), glIsEnabled(GL_AUTO_NORMAL), gd[0], gd[1], gs[0]);
    getmap(GL_MAP1_VERTEX_3);
    glPushAttrib(GL_ENABLE_BIT); glDisable(GL_MAP1_VERTEX_3); glEnable(GL_MAP2_NORMAL); glPopAttrib();
    printf("after enable-bit pop: map1 vertex3 %d map2 normal %d\n", glIsEnabled(GL_MAP1_VERTEX_3), glIsEnabled(GL_MAP2_NORMAL));
    GLboolean bb; glGetBooleanv(GL_MAP1_VERTEX_3, &bb); printf("glGetBooleanv(GL_MAP1_VERTEX_3) %d\n", bb);
    err("end");
    return 0;
}
