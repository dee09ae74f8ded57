/* Helpers shared by the lighting cases (light_*.c, pitfall_*.c); static, header-only, on top of case.h.
 *   lc_sphere_view / lc_sphere: a smooth-lit sphere (GL_TRIANGLES only, no quads), radius r at eye (0,0,-3).
 *   lc_grid / lc_prepare / lc_cell: a grid of flat-shaded cells; each cell is a fan of 4 triangles whose
 *     provoking (last) vertex is the test vertex, so the cell shows the lighting of exactly that vertex.
 *     The projection of each cell is C·MV⁻¹ (C places the cell on screen), so the test vertex may sit at any
 *     object position under any invertible modelview and still land in its cell.
 *   lc_print: prints float state with %.4f and with tiny values printed as 0, so text compares robustly. */
#ifndef FIXEDGL_LIGHT_COMMON_H
#define FIXEDGL_LIGHT_COMMON_H
#include "case.h"

static void lc_print(const char *what, const GLfloat *v, int n) {
    printf("%s:", what);
    for (int i = 0; i < n; i++) {
        float x = v[i];
        if (fabsf(x) < 5e-5f) x = 0.0f;
        printf(" %.4f", x);
    }
    printf("\n");
}
static void lc_printi(const char *what, const GLint *v, int n) {
    printf("%s:", what);
    for (int i = 0; i < n; i++) printf(" %d", v[i]);
    printf("\n");
}

static void lc_light4(GLenum light, GLenum pname, float a, float b, float c, float d) {
    GLfloat v[4] = {a, b, c, d};
    glLightfv(light, pname, v);
}
static void lc_mat4(GLenum face, GLenum pname, float a, float b, float c, float d) {
    GLfloat v[4] = {a, b, c, d};
    glMaterialfv(face, pname, v);
}
static void lc_model4(GLenum pname, float a, float b, float c, float d) {
    GLfloat v[4] = {a, b, c, d};
    glLightModelfv(pname, v);
}
/* Material (and scene ambient) all zero, so that each case can switch on exactly the term it checks. */
static void lc_black_material(void) {
    lc_mat4(GL_FRONT_AND_BACK, GL_AMBIENT, 0, 0, 0, 1);
    lc_mat4(GL_FRONT_AND_BACK, GL_DIFFUSE, 0, 0, 0, 1);
    lc_mat4(GL_FRONT_AND_BACK, GL_SPECULAR, 0, 0, 0, 1);
    lc_mat4(GL_FRONT_AND_BACK, GL_EMISSION, 0, 0, 0, 1);
    lc_model4(GL_LIGHT_MODEL_AMBIENT, 0, 0, 0, 1);
}
/* Any glGet flushes pending glMaterial calls (mesa-behaviour.md §1.4.6). */
static void lc_flush_material(void) {
    GLfloat c[4];
    glGetFloatv(GL_CURRENT_COLOR, c);
}

/* ---- sphere ---- */
/* Perspective view of a sphere at eye (0,0,-3); modelview is left as identity so that lights set next are
 * in eye coordinates. Clears colour (dark blue-grey) and depth and enables the depth test. */
static void lc_sphere_view(void) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.45, 0.45, -0.45, 0.45, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
}
/* Sphere of radius r centred on the object origin, 24 slices × 16 stacks of GL_TRIANGLES; normals are the
 * unit outward normals times ns (ns = 1 for unit normals). */
static void lc_sphere_ns(float r, float ns) {
    const int slices = 24, stacks = 16;
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < stacks; i++) {
        double t0 = M_PI * i / stacks, t1 = M_PI * (i + 1) / stacks;
        for (int j = 0; j < slices; j++) {
            double p0 = 2 * M_PI * j / slices, p1 = 2 * M_PI * (j + 1) / slices;
            double q[4][3] = {
                {sin(t0) * cos(p0), cos(t0), sin(t0) * sin(p0)},
                {sin(t1) * cos(p0), cos(t1), sin(t1) * sin(p0)},
                {sin(t1) * cos(p1), cos(t1), sin(t1) * sin(p1)},
                {sin(t0) * cos(p1), cos(t0), sin(t0) * sin(p1)},
            };
            /* two triangles, counter-clockwise seen from outside */
            static const int tri[6] = {0, 2, 1, 0, 3, 2};
            for (int k = 0; k < 6; k++) {
                const double *v = q[tri[k]];
                glNormal3f((float)(v[0] * ns), (float)(v[1] * ns), (float)(v[2] * ns));
                glVertex3f((float)(v[0] * r), (float)(v[1] * r), (float)(v[2] * r));
            }
        }
    }
    glEnd();
}
static void lc_sphere(float r) { lc_sphere_ns(r, 1.0f); }
/* Sphere at eye (0,0,-3): translate, draw, restore. */
static void lc_sphere_at3(float r) {
    glPushMatrix();
    glTranslatef(0, 0, -3);
    lc_sphere(r);
    glPopMatrix();
}

/* ---- grid of flat cells ---- */
static int lc_cols = 1, lc_rows = 1, lc_cs = 16;
static double lc_mvinv[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

/* Grid of cols×rows cells of cs pixels; the image must be (cols·cs)×(rows·cs). Flat shading, grey clear. */
static void lc_grid(int cols, int rows, int cs) {
    lc_cols = cols;
    lc_rows = rows;
    lc_cs = cs;
    glShadeModel(GL_FLAT);
    glDisable(GL_DEPTH_TEST);
    glClearColor(0.25f, 0.25f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
}
/* 4×4 inverse (column-major), by cofactors, in double. */
static void lc_inverse(const double *m, double *inv) {
    double t[16];
    t[0] = m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15] + m[9] * m[7] * m[14] + m[13] * m[6] * m[11] - m[13] * m[7] * m[10];
    t[4] = -m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15] - m[8] * m[7] * m[14] - m[12] * m[6] * m[11] + m[12] * m[7] * m[10];
    t[8] = m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15] + m[8] * m[7] * m[13] + m[12] * m[5] * m[11] - m[12] * m[7] * m[9];
    t[12] = -m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14] - m[8] * m[6] * m[13] - m[12] * m[5] * m[10] + m[12] * m[6] * m[9];
    t[1] = -m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15] - m[9] * m[3] * m[14] - m[13] * m[2] * m[11] + m[13] * m[3] * m[10];
    t[5] = m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15] + m[8] * m[3] * m[14] + m[12] * m[2] * m[11] - m[12] * m[3] * m[10];
    t[9] = -m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15] - m[8] * m[3] * m[13] - m[12] * m[1] * m[11] + m[12] * m[3] * m[9];
    t[13] = m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14] + m[8] * m[2] * m[13] + m[12] * m[1] * m[10] - m[12] * m[2] * m[9];
    t[2] = m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15] + m[5] * m[3] * m[14] + m[13] * m[2] * m[7] - m[13] * m[3] * m[6];
    t[6] = -m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15] - m[4] * m[3] * m[14] - m[12] * m[2] * m[7] + m[12] * m[3] * m[6];
    t[10] = m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15] + m[4] * m[3] * m[13] + m[12] * m[1] * m[7] - m[12] * m[3] * m[5];
    t[14] = -m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14] - m[4] * m[2] * m[13] - m[12] * m[1] * m[6] + m[12] * m[2] * m[5];
    t[3] = -m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11] - m[5] * m[3] * m[10] - m[9] * m[2] * m[7] + m[9] * m[3] * m[6];
    t[7] = m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11] + m[4] * m[3] * m[10] + m[8] * m[2] * m[7] - m[8] * m[3] * m[6];
    t[11] = -m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11] - m[4] * m[3] * m[9] - m[8] * m[1] * m[7] + m[8] * m[3] * m[5];
    t[15] = m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10] + m[4] * m[2] * m[9] + m[8] * m[1] * m[6] - m[8] * m[2] * m[5];
    double det = m[0] * t[0] + m[1] * t[4] + m[2] * t[8] + m[3] * t[12];
    for (int i = 0; i < 16; i++) inv[i] = t[i] / det;
}
/* Reads the current modelview (a glGet: it flushes pending glMaterial) and keeps its inverse for lc_cell. */
static void lc_prepare(void) {
    GLdouble m[16];
    glGetDoublev(GL_MODELVIEW_MATRIX, m);
    lc_inverse(m, lc_mvinv);
}
/* Forgets the modelview: lc_cell assumes identity (no glGet, for the call-order cases). */
static void lc_prepare_identity(void) {
    for (int i = 0; i < 16; i++) lc_mvinv[i] = (i % 5 == 0) ? 1.0 : 0.0;
}
/* Draws cell (col,row) (row 0 at the top) whose provoking vertex is the object point (x,y,z,w), with the
 * current normal; if colour is not NULL, glColor4fv(colour) is issued before every vertex inside Begin/End.
 * back != 0 winds the cell clockwise (back-facing). Leaves the matrix mode as GL_MODELVIEW. */
static void lc_cell_full(int col, int row, float x, float y, float z, float w, int back, const float *colour,
                         const float *ncorner, const float *ncentre) {
    int W = lc_cols * lc_cs, H = lc_rows * lc_cs;
    double x0 = col * lc_cs, y0 = (lc_rows - 1 - row) * lc_cs;
    double cx = x0 + lc_cs * 0.5 + 0.25, cy = y0 + lc_cs * 0.5 + 0.125;
    double ox = x / w, oy = y / w;
    /* C: clip = (ox' - ox)·w·1 + ndc(centre)·w, i.e. object x/y offsets are NDC offsets; z_clip = 0. */
    double ncx = 2.0 * cx / W - 1.0, ncy = 2.0 * cy / H - 1.0;
    double C[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, ncx - ox, ncy - oy, 0, 1};
    double P[16];
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++) {
            double s = 0;
            for (int k = 0; k < 4; k++) s += C[k * 4 + r] * lc_mvinv[c * 4 + k];
            P[c * 4 + r] = s;
        }
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(P);
    glMatrixMode(GL_MODELVIEW);
    /* corners as NDC offsets from the centre */
    double cxs[4] = {x0, x0 + lc_cs, x0 + lc_cs, x0}, cys[4] = {y0, y0, y0 + lc_cs, y0 + lc_cs};
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 4; k++) {
        int a = back ? (k + 1) % 4 : k, b = back ? k : (k + 1) % 4;
        int idx[2] = {a, b};
        for (int v = 0; v < 2; v++) {
            float dx = (float)((cxs[idx[v]] - cx) * 2.0 / W), dy = (float)((cys[idx[v]] - cy) * 2.0 / H);
            if (colour) glColor4fv(colour);
            if (ncorner) glNormal3fv(ncorner);
            glVertex4f((float)(ox + dx) * w, (float)(oy + dy) * w, z, w);
        }
        if (colour) glColor4fv(colour);
        if (ncentre) glNormal3fv(ncentre);
        glVertex4f(x, y, z, w);
    }
    glEnd();
}
static void lc_cell_c(int col, int row, float x, float y, float z, float w, int back, const float *colour) {
    lc_cell_full(col, row, x, y, z, w, back, colour, NULL, NULL);
}
/* As lc_cell, but the corners get normal ncorner and the provoking vertex ncentre (issued inside Begin/End). */
static void lc_cell_nn(int col, int row, float x, float y, float z, float w, int back, const float *ncorner,
                       const float *ncentre) {
    lc_cell_full(col, row, x, y, z, w, back, NULL, ncorner, ncentre);
}
static void lc_cell(int col, int row, float x, float y, float z, float w, int back) {
    lc_cell_c(col, row, x, y, z, w, back, NULL);
}
/* Cell at eye/object point (0,0,-3,1), front-facing, with normal (nx,ny,nz). */
static void lc_cell_n(int col, int row, float nx, float ny, float nz) {
    glNormal3f(nx, ny, nz);
    lc_cell(col, row, 0, 0, -3, 1, 0);
}
#endif
