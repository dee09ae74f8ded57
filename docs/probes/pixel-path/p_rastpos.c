/* run: gcc -O1 -ffp-contract=off -o p_rastpos p_rastpos.c -lOSMesa -lGLU -lGL -lm && LP_NUM_THREADS=0 ./p_rastpos > p_rastpos.out
 * glRasterPos / glWindowPos: transform arithmetic (fused vs unfused), clipping, raster colour
 * (lighting), texcoords, distance, validity, glGet forms. */
#include "pp.h"

static void getrp(float *p) { glGetFloatv(GL_CURRENT_RASTER_POSITION, p); }
static int valid(void) { GLboolean b; glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &b); return b; }
static void prp(const char *what) {
    float p[4], c[4], s[4], t[4], d; GLint ip[4], ic[4];
    getrp(p); glGetFloatv(GL_CURRENT_RASTER_COLOR, c); glGetFloatv(GL_CURRENT_RASTER_SECONDARY_COLOR, s);
    glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, t); glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &d);
    glGetIntegerv(GL_CURRENT_RASTER_POSITION, ip); glGetIntegerv(GL_CURRENT_RASTER_COLOR, ic);
    printf("%-44s valid=%d pos=(%.9g %.9g %.9g %.9g) ipos=(%d %d %d %d)\n", what, valid(), p[0], p[1], p[2], p[3], ip[0], ip[1], ip[2], ip[3]);
    printf("%-44s col=(%.9g %.9g %.9g %.9g) icol=(%d %d %d %d) sec=(%.9g %.9g %.9g %.9g)\n", "", c[0], c[1], c[2], c[3], ic[0], ic[1], ic[2], ic[3], s[0], s[1], s[2], s[3]);
    printf("%-44s tex=(%.9g %.9g %.9g %.9g) dist=%.9g\n", "", t[0], t[1], t[2], t[3], d);
}
static float frand(float a, float b) { return a + (b - a) * (float)rand() / (float)RAND_MAX; }

/* column-major M*P, unfused float, in Mesa's operation order */
static void xform(float *q, const float *m, const float *p) {
    for (int i = 0; i < 4; i++) q[i] = m[i] * p[0] + m[4 + i] * p[1] + m[8 + i] * p[2] + m[12 + i] * p[3];
}
static void xform_fma(float *q, const float *m, const float *p) {
    for (int i = 0; i < 4; i++) q[i] = fmaf(m[12 + i], p[3], fmaf(m[8 + i], p[2], fmaf(m[4 + i], p[1], m[i] * p[0])));
}

int main(void) {
    ctx_open(64, 48);
    printf("renderer: %s\n", glGetString(GL_RENDERER));
    GLint db; GLboolean dbl; glGetIntegerv(GL_DRAW_BUFFER, &db); glGetBooleanv(GL_DOUBLEBUFFER, &dbl);
    printf("initial state:\n"); prp("initial (no RasterPos call)");
    GLint ri; glGetIntegerv(GL_CURRENT_RASTER_INDEX, &ri); printf("GL_CURRENT_RASTER_INDEX = %d\n", ri);

    /* 1. forms: z/w defaults */
    ortho_window();
    glRasterPos2s(3, 4); prp("RasterPos2s(3,4) ortho(0,64,0,48,-1,1)");
    glRasterPos3i(3, 4, 0); prp("RasterPos3i(3,4,0)");
    glRasterPos2f(10.3f, 20.7f); prp("RasterPos2f(10.3,20.7)");
    glRasterPos2d(10.5, 20.5); prp("RasterPos2d(10.5,20.5)");
    glRasterPos2f(-0.5f, 2.5f); prp("RasterPos2f(-0.5,2.5) (x<0 -> invalid?)");
    glRasterPos4f(10, 20, 0.5f, 2); prp("RasterPos4f(10,20,0.5,2)");
    { GLshort v[4] = {1, 2, 0, 1}; glRasterPos4sv(v); prp("RasterPos4sv(1,2,0,1)"); }
    { GLdouble v[3] = {5.25, 6.75, -0.5}; glRasterPos3dv(v); prp("RasterPos3dv(5.25,6.75,-0.5)"); }
    glRasterPos3f(5, 5, 1.0f); prp("RasterPos3f(5,5,1.0) z_eye=-1 far edge");
    glRasterPos3f(5, 5, -1.0f); prp("RasterPos3f(5,5,-1.0) near edge");
    glRasterPos3f(5, 5, -1.0001f); prp("RasterPos3f(5,5,-1.0001) beyond near");
    glRasterPos3f(5, 5, 0); glRasterPos3f(5, 5, 1.0001f); prp("RasterPos3f(5,5,1.0001) beyond far (after valid 5,5,0)");
    glRasterPos2f(64, 48); prp("RasterPos2f(64,48) (x==w edge)");
    glRasterPos2f(64.001f, 10); prp("RasterPos2f(64.001,10)");
    glRasterPos4f(0, 0, 0, -1); prp("RasterPos4f(0,0,0,-1)");
    glRasterPos4f(0, 0, 0, 0); prp("RasterPos4f(0,0,0,0) (w=0)");
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glMatrixMode(GL_MODELVIEW);
    glRasterPos4f(0, 0, 0, 0); prp("RasterPos4f(0,0,0,0) identity proj");
    glRasterPos4f(-2, 1, 0.5, -2); prp("RasterPos4f(-2,1,0.5,-2) identity (w<0 but |x|<=|w|)");
    ortho_window();

    /* 2. user clip planes */
    { GLdouble eq[4] = {1, 0, 0, -20}; glClipPlane(GL_CLIP_PLANE0, eq); glEnable(GL_CLIP_PLANE0);
      glRasterPos2f(19, 5); prp("clip plane x>=20, RasterPos2f(19,5)");
      glRasterPos2f(20, 5); prp("clip plane x>=20, RasterPos2f(20,5)");
      glDisable(GL_CLIP_PLANE0); }

    /* 3. begin/end error */
    err(); glBegin(GL_POINTS); glRasterPos2f(1, 1); glEnd(); printf("RasterPos inside Begin/End: %s\n", en(err()));
    glBegin(GL_POINTS); glWindowPos2f(1, 1); glEnd(); printf("WindowPos inside Begin/End: %s\n", en(err()));

    /* 4. arithmetic: random matrices, viewport, depth range: compare against models */
    {
        int n = 2000, m_unf = 0, m_fma = 0, m_unf_z = 0, m_fma_z = 0, nvalid = 0, m_w = 0, m_pfma_unf = 0;
        srand(1);
        for (int k = 0; k < n; k++) {
            float mv[16], pr[16], v[4], eye[4], clip[4], eyef[4], clipf[4];
            for (int i = 0; i < 16; i++) { mv[i] = frand(-2, 2); pr[i] = frand(-2, 2); }
            mv[15] = frand(0.5f, 2); pr[15] = frand(2, 4);
            int vx = rand() % 20, vy = rand() % 20, vw = 5 + rand() % 50, vh = 5 + rand() % 40;
            float n0 = frand(0, 1), f0 = frand(0, 1);
            for (int i = 0; i < 4; i++) v[i] = frand(-1, 1);
            v[3] = frand(0.5f, 2);
            glViewport(vx, vy, vw, vh); glDepthRange(n0, f0);
            glMatrixMode(GL_PROJECTION); glLoadMatrixf(pr); glMatrixMode(GL_MODELVIEW); glLoadMatrixf(mv);
            glRasterPos4fv(v);
            float p[4]; getrp(p);
            xform(eye, mv, v); xform(clip, pr, eye);
            xform_fma(eyef, mv, v); xform_fma(clipf, pr, eyef);
            int inside = !(clip[0] > clip[3] || clip[0] < -clip[3] || clip[1] > clip[3] || clip[1] < -clip[3] || clip[2] < -clip[3] || clip[2] > clip[3]);
            if (!valid()) { if (inside) printf("  case %d: model inside but GL invalid\n", k); continue; }
            nvalid++;
            double dn, df; { GLfloat dr[2]; glGetFloatv(GL_DEPTH_RANGE, dr); dn = dr[0]; df = dr[1]; }
            float sx = 0.5f * vw, tx = 0.5f * vw + vx, sy = 0.5f * vh, ty = 0.5f * vh + vy;
            float sz = 0.5 * (df - dn), tz = 0.5 * (dn + df);
            float d = clip[3] == 0 ? 1 : 1.0f / clip[3];
            float nd[3] = {clip[0] * d, clip[1] * d, clip[2] * d};
            float wu[3] = {nd[0] * sx + tx, nd[1] * sy + ty, nd[2] * sz + tz};
            float wf[3] = {fmaf(nd[0], sx, tx), fmaf(nd[1], sy, ty), fmaf(nd[2], sz, tz)};
            float df_ = clipf[3] == 0 ? 1 : 1.0f / clipf[3];
            float ndf[3] = {clipf[0] * df_, clipf[1] * df_, clipf[2] * df_};
            float wpf[3] = {fmaf(ndf[0], sx, tx), fmaf(ndf[1], sy, ty), fmaf(ndf[2], sz, tz)};
            if (fbits(p[0]) == fbits(wu[0]) && fbits(p[1]) == fbits(wu[1])) m_unf++;
            if (fbits(p[0]) == fbits(wf[0]) && fbits(p[1]) == fbits(wf[1])) m_fma++;
            if (fbits(p[0]) == fbits(wpf[0]) && fbits(p[1]) == fbits(wpf[1])) m_pfma_unf++;
            if (fbits(p[2]) == fbits(wu[2])) m_unf_z++;
            if (fbits(p[2]) == fbits(wf[2])) m_fma_z++;
            if (fbits(p[3]) == fbits(clip[3])) m_w++;
            else if (k < 2000 && m_w < 5) printf("  w mismatch case %d: %.9g vs %.9g\n", k, p[3], clip[3]);
        }
        printf("random RasterPos4fv: %d cases, %d valid; xy exact: unfused-all %d, fma-viewport-only %d, fma-everywhere %d; z exact: unfused %d, fma %d; w==clip.w(unfused): %d\n",
               n, nvalid, m_unf, m_fma, m_pfma_unf, m_unf_z, m_fma_z, m_w);
        glDepthRange(0, 1);
    }

    /* 5. depth range and z */
    ortho_window();
    glDepthRange(0.25, 0.75); glRasterPos3f(1, 1, 0.5f); prp("DepthRange(.25,.75) RasterPos3f(1,1,0.5) (ortho z_ndc=-0.5)");
    glDepthRange(1, 0); glRasterPos3f(1, 1, 0.5f); prp("DepthRange(1,0) RasterPos3f(1,1,0.5)");
    glDepthRange(0, 1);
    /* depth clamp */
    glEnable(GL_DEPTH_CLAMP);
    glRasterPos3f(5, 5, -3.0f); prp("DEPTH_CLAMP on, RasterPos3f(5,5,-3) (z_ndc=3)");
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-1, 1, -1, 1, 1, 10); glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glRasterPos3f(0, 0, -5); prp("DEPTH_CLAMP on, frustum(1,10) eye z=-5 (w=5)");
    glRasterPos3f(0, 0, -0.5f); prp("DEPTH_CLAMP on, frustum, eye z=-0.5 (before near)");
    glDisable(GL_DEPTH_CLAMP);
    glRasterPos3f(0, 0, -5); prp("frustum(1,10) eye z=-5, no clamp");
    glRasterPos3f(1, 2, -5); prp("frustum eye (1,2,-5)");
    ortho_window();

    /* 6. colours with lighting off: clamping? */
    glColor4f(1.5f, -0.5f, 0.3f, 2.0f); glSecondaryColor3f(0.25f, 2.0f, -1.0f);
    glRasterPos2f(5, 5); prp("lighting off, Color4f(1.5,-.5,.3,2), Sec(.25,2,-1)");
    glColor4ub(10, 20, 30, 40); glRasterPos2f(5, 5); prp("Color4ub(10,20,30,40)");
    glWindowPos2f(3, 3); glColor4f(1.5f, -0.5f, 0.3f, 2.0f); prp("WindowPos2f(3,3) then glColor (no update)");
    glWindowPos2f(3, 3); prp("WindowPos2f(3,3) after Color4f(1.5,-.5,.3,2)");
    glColor4f(1, 1, 1, 1); glSecondaryColor3f(0, 0, 0);

    /* 7. texture coords: texture matrix and texgen */
    glTexCoord4f(0.5f, 0.25f, 2, 1);
    glMatrixMode(GL_TEXTURE); glLoadIdentity(); glTranslatef(1, 2, 3); glScalef(2, 2, 2); glMatrixMode(GL_MODELVIEW);
    glRasterPos2f(5, 6); prp("TexCoord(.5,.25,2,1), texmat T(1,2,3)S(2)");
    glWindowPos2f(5, 6); prp("WindowPos2f: texcoords (texmat not applied?)");
    glMatrixMode(GL_TEXTURE); glLoadIdentity(); glMatrixMode(GL_MODELVIEW);
    { GLfloat pl[4] = {0.1f, 0.2f, 0, 0.5f}; glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR); glTexGenfv(GL_S, GL_OBJECT_PLANE, pl);
      glEnable(GL_TEXTURE_GEN_S); glRasterPos2f(5, 6); prp("texgen S object (0.1,0.2,0,0.5) at (5,6)"); glDisable(GL_TEXTURE_GEN_S); }
    glTexCoord4f(0, 0, 0, 1);

    /* 8. distance and fog coord */
    glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glTranslatef(3, 4, 0);
    glRasterPos2f(0, 0); prp("MV T(3,4,0), RasterPos2f(0,0): dist=5?");
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE); glFogCoordf(7.5f);
    glRasterPos2f(0, 0); prp("FOG_COORD source, FogCoord 7.5");
    glWindowPos2f(1, 1); prp("WindowPos with FOG_COORD source");
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
    glWindowPos2f(1, 1); prp("WindowPos with FRAGMENT_DEPTH source");
    glLoadIdentity();

    /* 9. window pos z, depth range */
    glWindowPos3f(2.5f, 3.25f, 0.5f); prp("WindowPos3f(2.5,3.25,0.5)");
    glWindowPos3f(2.5f, 3.25f, 1.5f); prp("WindowPos3f(.., 1.5)");
    glWindowPos3f(-2.5f, -3.25f, -1); prp("WindowPos3f(-2.5,-3.25,-1) (negative ok?)");
    glDepthRange(0.2, 0.6); glWindowPos3f(1, 1, 0.5f); prp("DepthRange(.2,.6) WindowPos3f(1,1,.5)"); glDepthRange(0, 1);
    glWindowPos3d(1e6, 2e6, 0.25); prp("WindowPos3d(1e6,2e6,.25)");
    glWindowPos2i(7, 8); prp("WindowPos2i(7,8)");
    glRasterPos2f(-10, -10); prp("RasterPos invalid (-10,-10): pos kept?");
    glWindowPos2s(9, 9); prp("WindowPos2s(9,9) makes valid again");
    /* integer get rounding */
    glWindowPos2f(2.5f, -2.5f); prp("WindowPos2f(2.5,-2.5): integer get rounding");
    glWindowPos2f(3.5f, 1.49f); prp("WindowPos2f(3.5,1.49)");
    ctx_close();
    return 0;
}
