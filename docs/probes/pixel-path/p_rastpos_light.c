/* run: gcc -O1 -ffp-contract=off -o p_rastpos_light p_rastpos_light.c -lOSMesa -lGLU -lGL -lm && LP_NUM_THREADS=0 ./p_rastpos_light > p_rastpos_light.out
 * Lit raster colour (rastpos.c shade_rastpos) vs an exact C model: random lights/materials,
 * MV = T(t)*S(s).  Also shows the object-space-vertex bug, two-side and NORMALIZE being ignored. */
#include "pp.h"
static float fr(float a, float b) { return a + (b - a) * (float)rand() / (float)RAND_MAX; }
static float dot3(const float *a, const float *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static void norm3(float *v) { float l = dot3(v, v); if (l) { l = 1.0f / sqrtf(l); v[0] *= l; v[1] *= l; v[2] *= l; } }
static float cl(float x) { return x < 0 ? 0 : x > 1 ? 1 : x; }

typedef struct { int on; float pos[4], amb[4], dif[4], spe[4], sdir[3], sexp, scut, kc, kl, kq; } Light;
typedef struct { float amb[4], dif[4], spe[4], emi[4], shin; } Mat;

/* model of shade_rastpos; eyemode: _NeedEyeCoords; vtx: the vertex Mesa passes (vObj) */
static void model(Light *L, int nl, Mat *m, const float *model_amb, int local, int sep, int eyemode,
                  const float *vtx, const float *normal, float *rc, float *rs) {
    float d4[4], s4[3] = {0, 0, 0};
    for (int i = 0; i < 3; i++) { d4[i] = m->emi[i]; d4[i] += m->amb[i] * model_amb[i]; }
    d4[3] = cl(m->dif[3]);
    float ezd[3] = {0, 0, 1};
    for (int li = 0; li < nl; li++) {
        Light *l = &L[li]; if (!l->on) continue;
        float matA[3], matD[3], matS[3];
        for (int i = 0; i < 3; i++) { matA[i] = l->amb[i] * m->amb[i]; matD[i] = l->dif[i] * m->dif[i]; matS[i] = l->spe[i] * m->spe[i]; }
        int positional = l->pos[3] != 0, spot = l->scut != 180;
        float P[3] = {l->pos[0], l->pos[1], l->pos[2]};
        float nsd[3] = {l->sdir[0], l->sdir[1], l->sdir[2]}; norm3(nsd); norm3(nsd);
        float cosc = cosf(l->scut * M_PI / 180.0); if (cosc < 0) cosc = 0;
        float VP[3], att = 1, vpinf[3], hinf[3], vpinf_att = 1;
        if (!positional) {
            vpinf[0] = P[0]; vpinf[1] = P[1]; vpinf[2] = P[2]; norm3(vpinf);
            for (int i = 0; i < 3; i++) hinf[i] = vpinf[i] + ezd[i]; norm3(hinf);
            if (spot) { float pv = -dot3(vpinf, nsd); vpinf_att = pv > cosc ? powf(pv, l->sexp) : 0; }
            VP[0] = vpinf[0]; VP[1] = vpinf[1]; VP[2] = vpinf[2]; att = vpinf_att;
        } else {
            float wi = 1.0f / l->pos[3]; P[0] *= wi; P[1] *= wi; P[2] *= wi;
            for (int i = 0; i < 3; i++) VP[i] = P[i] - vtx[i];
            float d = sqrtf(dot3(VP, VP));
            if (d > 1.0e-6F) { float invd = 1.0F / d; VP[0] *= invd; VP[1] *= invd; VP[2] *= invd; }
            att = 1.0F / (l->kc + d * (l->kl + d * l->kq));
            if (spot) { float pv = -dot3(VP, nsd); if (pv < cosc) continue; att *= powf(pv, l->sexp); }
        }
        if (att < 1e-3F) continue;
        float ndv = dot3(normal, VP);
        if (ndv < 0.0F) { for (int i = 0; i < 3; i++) d4[i] += att * matA[i]; continue; }
        float dc[3], sc[3] = {0, 0, 0};
        for (int i = 0; i < 3; i++) { dc[i] = matA[i]; dc[i] += ndv * matD[i]; }
        const float *h; float v[3];
        if (local) { v[0] = vtx[0]; v[1] = vtx[1]; v[2] = vtx[2]; norm3(v); for (int i = 0; i < 3; i++) VP[i] -= v[i]; norm3(VP); h = VP; }
        else if (positional) { for (int i = 0; i < 3; i++) VP[i] += ezd[i]; norm3(VP); h = VP; }
        else h = hinf;
        float ndh = dot3(normal, h);
        if (ndh > 0.0F) {
            float sp = powf(ndh, m->shin);
            if (sp > 1.0e-10F) { if (sep) for (int i = 0; i < 3; i++) sc[i] += sp * matS[i]; else for (int i = 0; i < 3; i++) dc[i] += sp * matS[i]; }
        }
        for (int i = 0; i < 3; i++) { d4[i] += att * dc[i]; s4[i] += att * sc[i]; }
    }
    for (int i = 0; i < 3; i++) { rc[i] = cl(d4[i]); rs[i] = cl(s4[i]); }
    rc[3] = cl(d4[3]); rs[3] = 1;
    (void)eyemode;
}

int main(void) {
    ctx_open(64, 64);
    glViewport(0, 0, 64, 64);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-100, 100, -100, 100, -100, 100);
    glMatrixMode(GL_MODELVIEW);
    /* A: the object-space vertex bug */
    glLoadIdentity(); glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    { float p[4] = {0, 0, 0, 1}, z[4] = {0, 0, 0, 1}; glLightfv(GL_LIGHT0, GL_POSITION, p);
      glLightModelfv(GL_LIGHT_MODEL_AMBIENT, z); float mz[4] = {0, 0, 0, 1}; glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, mz);
      float md[4] = {1, 1, 1, 1}; glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, md); }
    glNormal3f(0, 0, 1);
    float c[4];
    glTranslatef(0, 0, -5); glRasterPos3f(1, 0, 0); glGetFloatv(GL_CURRENT_RASTER_COLOR, c);
    printf("A: light at eye origin, MV=T(0,0,-5), vertex obj (1,0,0) eye (1,0,-5), N=(0,0,1), diffuse only\n");
    printf("   raster colour %.7f (spec-correct N.L = 5/sqrt(26) = %.7f; object-space vertex gives N.L=0 -> 0)\n", c[0], 5 / sqrt(26));
    glLoadIdentity(); glRasterPos3f(1, 0, -5); glGetFloatv(GL_CURRENT_RASTER_COLOR, c);
    printf("   same eye position with MV=I: %.7f\n", c[0]);
    /* B: two-side: back material ignored; normal facing away */
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    { float bd[4] = {0, 1, 0, 1}; glMaterialfv(GL_BACK, GL_DIFFUSE, bd); float be[4] = {0, 0, 0.5f, 1}; glMaterialfv(GL_BACK, GL_EMISSION, be); }
    glNormal3f(0, 0, -1); glRasterPos3f(1, 0, -5); glGetFloatv(GL_CURRENT_RASTER_COLOR, c);
    printf("B: TWO_SIDE on, back diffuse (0,1,0), back emission (0,0,.5), N=(0,0,-1): raster colour (%.7f %.7f %.7f %.7f)\n", c[0], c[1], c[2], c[3]);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
    /* C: normal length / GL_NORMALIZE */
    glNormal3f(0, 0, 0.5f); glRasterPos3f(0, 0, -5); glGetFloatv(GL_CURRENT_RASTER_COLOR, c);
    printf("C: N=(0,0,0.5) no NORMALIZE: %.7f\n", c[0]);
    glEnable(GL_NORMALIZE); glRasterPos3f(0, 0, -5); glGetFloatv(GL_CURRENT_RASTER_COLOR, c); glDisable(GL_NORMALIZE);
    printf("   N=(0,0,0.5) with GL_NORMALIZE: %.7f (1.0 if normalized)\n", c[0]);
    /* D: alpha = material diffuse alpha, clamped; colour material */
    { float md[4] = {1, 1, 1, 0.25f}; glMaterialfv(GL_FRONT, GL_DIFFUSE, md); }
    glNormal3f(0, 0, 1); glRasterPos3f(0, 0, -5); glGetFloatv(GL_CURRENT_RASTER_COLOR, c);
    printf("D: diffuse alpha .25: alpha %.7f\n", c[3]);
    glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE); glEnable(GL_COLOR_MATERIAL); glColor4f(0.5f, 0.25f, 1, 0.75f);
    glRasterPos3f(0, 0, -5); glGetFloatv(GL_CURRENT_RASTER_COLOR, c);
    printf("   COLOR_MATERIAL(DIFFUSE), glColor(.5,.25,1,.75): (%.7f %.7f %.7f %.7f)\n", c[0], c[1], c[2], c[3]);
    glDisable(GL_COLOR_MATERIAL); glColor4f(1, 1, 1, 1);
    /* E: spot cone boundary: positional uses >=, directional uses > ; check exactly at cos */
    glDisable(GL_LIGHTING);

    /* random comparison */
    int N = 3000, exact = 0, exact_eyevert = 0, close1 = 0; double worst = 0;
    srand(7);
    for (int k = 0; k < N; k++) {
        Light L[3]; Mat m; float mamb[4];
        int nl = 1 + rand() % 3, local = rand() % 4 == 0, sep = rand() % 3 == 0;
        glLoadIdentity();
        glEnable(GL_LIGHTING);
        for (int i = 0; i < 3; i++) {
            Light *l = &L[i]; l->on = i < nl;
            int positional = rand() % 2;
            for (int j = 0; j < 3; j++) { l->pos[j] = fr(-20, 20); l->amb[j] = fr(0, 0.5f); l->dif[j] = fr(0, 1); l->spe[j] = fr(0, 1); l->sdir[j] = fr(-1, 1); }
            l->pos[3] = positional ? fr(0.5f, 2) : 0; l->amb[3] = l->dif[3] = l->spe[3] = 1;
            l->scut = rand() % 3 == 0 ? fr(10, 90) : 180; l->sexp = fr(0, 20);
            l->kc = rand() % 2 ? 1 : fr(0.5f, 2); l->kl = rand() % 2 ? 0 : fr(0, 0.1f); l->kq = rand() % 2 ? 0 : fr(0, 0.01f);
            GLenum g = GL_LIGHT0 + i;
            if (!l->on) { glDisable(g); continue; }
            glEnable(g);
            glLightfv(g, GL_POSITION, l->pos); glLightfv(g, GL_AMBIENT, l->amb); glLightfv(g, GL_DIFFUSE, l->dif); glLightfv(g, GL_SPECULAR, l->spe);
            glLightfv(g, GL_SPOT_DIRECTION, l->sdir); glLightf(g, GL_SPOT_CUTOFF, l->scut); glLightf(g, GL_SPOT_EXPONENT, l->sexp);
            glLightf(g, GL_CONSTANT_ATTENUATION, l->kc); glLightf(g, GL_LINEAR_ATTENUATION, l->kl); glLightf(g, GL_QUADRATIC_ATTENUATION, l->kq);
        }
        for (int j = 0; j < 3; j++) { m.amb[j] = fr(0, 1); m.dif[j] = fr(0, 1); m.spe[j] = fr(0, 1); m.emi[j] = fr(0, 0.3f); mamb[j] = fr(0, 0.3f); }
        m.amb[3] = 1; m.dif[3] = fr(-0.2f, 1.2f); m.spe[3] = 1; m.emi[3] = 1; m.shin = rand() % 5 == 0 ? 0 : fr(0, 128); mamb[3] = 1;
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, m.amb); glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, m.dif);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, m.spe); glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, m.emi);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m.shin);
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, mamb); glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, local);
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, sep ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
        float t[3] = {(float)(rand() % 21 - 10), (float)(rand() % 21 - 10), (float)(rand() % 21 - 10)};
        float s = (rand() % 3 == 0) ? 2.0f : 1.0f;
        glTranslatef(t[0], t[1], t[2]); glScalef(s, s, s);
        float nrm[3] = {fr(-1, 1), fr(-1, 1), fr(-1, 1)};
        float v[3] = {fr(-20, 20), fr(-20, 20), fr(-20, 20)};
        glNormal3fv(nrm); glRasterPos3fv(v);
        float gc[4], gs[4]; glGetFloatv(GL_CURRENT_RASTER_COLOR, gc); glGetFloatv(GL_CURRENT_RASTER_SECONDARY_COLOR, gs);
        int anypos = 0, anyspot = 0; for (int i = 0; i < nl; i++) { anypos |= L[i].pos[3] != 0; anyspot |= L[i].scut != 180; }
        int eyemode = anypos || anyspot || local || sep || s != 1;
        float n2[3] = {nrm[0], nrm[1], nrm[2]};
        if (eyemode && s != 1) { float is = 1.0f / s; n2[0] = nrm[0] * is; n2[1] = nrm[1] * is; n2[2] = nrm[2] * is; }
        /* In object mode Mesa works in object space: light pos = inv(MV)*P (translation only: dirs unchanged). */
        float rc[4], rs[4];
        model(L, nl, &m, mamb, local, sep, eyemode, v, n2, rc, rs);
        int ok = 1; double e = 0;
        for (int i = 0; i < 4; i++) { if (fbits(rc[i]) != fbits(gc[i])) ok = 0; if (fbits(rs[i]) != fbits(gs[i])) ok = 0; e = fmax(e, fabs(rc[i] - gc[i])); e = fmax(e, fabs(rs[i] - gs[i])); }
        if (ok) exact++; else if (e < 1e-6) close1++;
        if (e > worst) worst = e;
        if (!ok && e >= 1e-6 && worst == e) printf("  mismatch case %d eyemode=%d s=%g: gl (%.7f %.7f %.7f %.7f) model (%.7f %.7f %.7f %.7f)\n", k, eyemode, s, gc[0], gc[1], gc[2], gc[3], rc[0], rc[1], rc[2], rc[3]);
        /* also: model with the spec-correct eye vertex, to show the difference */
        if (eyemode) {
            float ve[3] = {v[0] * s + t[0], v[1] * s + t[1], v[2] * s + t[2]}, r2[4], s2[4];
            model(L, nl, &m, mamb, local, sep, eyemode, ve, n2, r2, s2);
            int ok2 = 1; for (int i = 0; i < 4; i++) if (fbits(r2[i]) != fbits(gc[i]) || fbits(s2[i]) != fbits(gs[i])) ok2 = 0;
            exact_eyevert += ok2;
        }
    }
    printf("random lit RasterPos: %d cases: model(object-space vertex) bit-exact %d, within 1e-6 %d, worst abs err %.3g; model with eye-space vertex exact in only %d\n",
           N, exact, close1, worst, exact_eyevert);
    ctx_close();
    return 0;
}
