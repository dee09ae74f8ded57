/* Per-pixel Phong shading for the conformance suite (GL_WIN_phong_shading).
 *
 * fixedgl implements GL_WIN_phong_shading: glShadeModel(GL_PHONG_WIN) lights every fragment
 * with the fixed-function lighting equation. Mesa has no such mode, so on Mesa the same case
 * draws with a GLSL 1.20 program that evaluates that equation per fragment from the
 * gl_LightSource[] / gl_FrontMaterial / gl_BackMaterial built-ins and the eye-space position
 * and normal interpolated from the vertex shader. Which path runs is decided at run time by
 * GL_EXTENSIONS, so one binary serves both implementations.
 *
 * The GLSL program copies the state it needs (which lights are on, light model, colour
 * material, GL_NORMALIZE) from GL queries at phong_on() time, and mirrors Mesa's
 * fixed-function quirks that fixedgl's one lighting function also has (mesa-behaviour.md §1:
 * strict spot cone with |s|^e, shininess-0 LIT, pow(0, y) = 0, the vertex w ignored).
 *
 * Use: set up lights and materials as usual, call phong_on() just before drawing and
 * phong_off() after. Points and lines are lit per vertex under GL_WIN_phong_shading, so for
 * them the Mesa reference is plain fixed-function smooth shading: call phong_on_fixed().
 */
#ifndef FIXEDGL_PHONG_H
#define FIXEDGL_PHONG_H
#include "case.h"

#ifndef GL_PHONG_WIN
#define GL_PHONG_WIN 0x80EA
#define GL_PHONG_HINT_WIN 0x80EB
#endif

typedef unsigned int (*pfn_create_shader)(GLenum);
typedef void (*pfn_shader_source)(unsigned int, GLsizei, const char *const *, const GLint *);
typedef void (*pfn_uint)(unsigned int);
typedef unsigned int (*pfn_create_program)(void);
typedef void (*pfn_attach)(unsigned int, unsigned int);
typedef void (*pfn_get_iv)(unsigned int, GLenum, GLint *);
typedef void (*pfn_get_log)(unsigned int, GLsizei, GLsizei *, char *);
typedef GLint (*pfn_get_loc)(unsigned int, const char *);
typedef void (*pfn_uniform1i)(GLint, GLint);

static const char *phong_vs =
    "#version 120\n"
    "uniform bool u_normalize;\n"
    "varying vec3 v_eye;\n"
    "varying vec3 v_normal;\n"
    "varying vec4 v_color;\n"
    "void main() {\n"
    "  v_eye = (gl_ModelViewMatrix * gl_Vertex).xyz;\n" /* w not divided (§1.1) */
    "  vec3 n = gl_NormalMatrix * gl_Normal;\n"
    "  v_normal = u_normalize ? normalize(n) : n;\n"
    "  v_color = gl_Color;\n"
    "  gl_Position = ftransform();\n"
    "}\n";

static const char *phong_fs =
    "#version 120\n"
    "uniform bool u_light[8];\n"
    "uniform bool u_local_viewer, u_two_side, u_separate, u_cm;\n"
    "uniform int u_cm_face;\n" /* 1 front, 2 back, 3 both */
    "uniform int u_cm_mode;\n" /* 1 ambient, 2 diffuse, 3 ambient+diffuse, 4 specular, 5 emission */
    "varying vec3 v_eye;\n"
    "varying vec3 v_normal;\n"
    "varying vec4 v_color;\n"
    "float qpow(float x, float y) { return x == 0.0 ? 0.0 : pow(x, y); }\n"
    "vec3 nrm(vec3 v) { float l2 = dot(v, v); return l2 == 0.0 ? v : v * inversesqrt(l2); }\n"
    "void face(bool back, out vec4 pri, out vec3 sec) {\n"
    "  vec4 ma = back ? gl_BackMaterial.ambient : gl_FrontMaterial.ambient;\n"
    "  vec4 md = back ? gl_BackMaterial.diffuse : gl_FrontMaterial.diffuse;\n"
    "  vec4 ms = back ? gl_BackMaterial.specular : gl_FrontMaterial.specular;\n"
    "  vec4 me = back ? gl_BackMaterial.emission : gl_FrontMaterial.emission;\n"
    "  float sh = back ? gl_BackMaterial.shininess : gl_FrontMaterial.shininess;\n"
    "  if (u_cm && (u_cm_face == 3 || (u_cm_face == 1 && !back) || (u_cm_face == 2 && back))) {\n"
    "    if (u_cm_mode == 1 || u_cm_mode == 3) ma = v_color;\n"
    "    if (u_cm_mode == 2 || u_cm_mode == 3) md = v_color;\n"
    "    if (u_cm_mode == 4) ms = v_color;\n"
    "    if (u_cm_mode == 5) me = v_color;\n"
    "  }\n"
    "  bool shin0 = gl_FrontMaterial.shininess == 0.0 && (!u_two_side || gl_BackMaterial.shininess == 0.0);\n"
    "  float sgn = back ? -1.0 : 1.0;\n"
    "  vec3 n = nrm(v_normal);\n"
    "  vec3 c = me.rgb + gl_LightModel.ambient.rgb * ma.rgb;\n"
    "  vec3 s = vec3(0.0);\n"
    "  vec3 eyedir = nrm(v_eye);\n"
    "  for (int i = 0; i < 8; i++) {\n"
    "    if (!u_light[i]) continue;\n"
    "    vec4 p = gl_LightSource[i].position;\n"
    "    bool positional = p.w != 0.0;\n"
    "    vec3 vp; float d = 0.0;\n"
    "    if (positional) { vec3 dd = p.xyz / p.w - v_eye; float r = inversesqrt(dot(dd, dd)); vp = dd * r; d = 1.0 / r; }\n"
    "    else vp = nrm(p.xyz);\n"
    "    float kc = gl_LightSource[i].constantAttenuation, kl = gl_LightSource[i].linearAttenuation, kq = gl_LightSource[i].quadraticAttenuation;\n"
    "    bool attenuated = positional && (kc != 1.0 || kl != 0.0 || kq != 0.0);\n"
    "    bool spot = gl_LightSource[i].spotCutoff != 180.0;\n"
    "    float att = attenuated ? 1.0 / (kc + kl * d + kq * (d * d)) : 1.0;\n"
    "    if (spot) {\n"
    "      float sd = -dot(vp, nrm(gl_LightSource[i].spotDirection));\n"
    "      float cc = max(gl_LightSource[i].spotCosCutoff, 0.0);\n"
    "      att *= sd > cc ? qpow(abs(sd), gl_LightSource[i].spotExponent) : 0.0;\n"
    "    }\n"
    "    float nl = sgn * dot(n, vp);\n"
    "    float spec = 0.0;\n"
    "    if (nl > 0.0) {\n"
    "      if (shin0) spec = (attenuated || spot) ? pow(nl, nl) : 1.0;\n"
    "      else {\n"
    "        vec3 h = u_local_viewer ? nrm(vp - eyedir) : nrm(vp + vec3(0.0, 0.0, 1.0));\n"
    "        spec = qpow(max(sgn * dot(n, h), 0.0), sh);\n"
    "      }\n"
    "    }\n"
    "    c += gl_LightSource[i].ambient.rgb * ma.rgb * att;\n"
    "    c += gl_LightSource[i].diffuse.rgb * md.rgb * (max(nl, 0.0) * att);\n"
    "    vec3 st = gl_LightSource[i].specular.rgb * ms.rgb * (spec * att);\n"
    "    if (u_separate) s += st; else c += st;\n"
    "  }\n"
    "  pri = clamp(vec4(c, md.a), 0.0, 1.0);\n"
    "  sec = clamp(s, 0.0, 1.0);\n"
    "}\n"
    "void main() {\n"
    "  vec4 pri; vec3 sec;\n"
    "  face(u_two_side && !gl_FrontFacing, pri, sec);\n"
    "  gl_FragColor = clamp(vec4(pri.rgb + sec, pri.a), 0.0, 1.0);\n"
    "}\n";

static unsigned int phong_prog;

/* 1 when the implementation has GL_WIN_phong_shading (fixedgl), 0 on Mesa. */
static int phong_native(void) {
    const char *e = (const char *)glGetString(GL_EXTENSIONS);
    return e && strstr(e, "GL_WIN_phong_shading") != NULL;
}

static void *phong_proc(const char *name) {
    void *p = (void *)OSMesaGetProcAddress(name);
    if (!p) { fprintf(stderr, "phong.h: %s missing\n", name); exit(2); }
    return p;
}

static unsigned int phong_compile(GLenum type, const char *src) {
    unsigned int s = ((pfn_create_shader)phong_proc("glCreateShader"))(type);
    ((pfn_shader_source)phong_proc("glShaderSource"))(s, 1, &src, NULL);
    ((pfn_uint)phong_proc("glCompileShader"))(s);
    GLint ok = 0;
    ((pfn_get_iv)phong_proc("glGetShaderiv"))(s, 0x8B81 /* GL_COMPILE_STATUS */, &ok);
    if (!ok) {
        char log[2048];
        ((pfn_get_log)phong_proc("glGetShaderInfoLog"))(s, sizeof log, NULL, log);
        fprintf(stderr, "phong.h: shader compile failed: %s\n", log);
        exit(2);
    }
    return s;
}

static void phong_uniform(const char *name, GLint v) {
    GLint loc = ((pfn_get_loc)phong_proc("glGetUniformLocation"))(phong_prog, name);
    ((pfn_uniform1i)phong_proc("glUniform1i"))(loc, v);
}

/* Selects per-pixel lighting: GL_PHONG_WIN where available, else the GLSL reference program
 * loaded with the current fixed-function state. */
static void phong_on(void) {
    if (phong_native()) {
        glHint(GL_PHONG_HINT_WIN, GL_NICEST);
        glShadeModel(GL_PHONG_WIN);
        return;
    }
    if (!glIsEnabled(GL_LIGHTING)) {
        /* Without lighting GL_PHONG_WIN is smooth shading: the reference is fixed function. */
        glShadeModel(GL_SMOOTH);
        return;
    }
    if (!phong_prog) {
        phong_prog = ((pfn_create_program)phong_proc("glCreateProgram"))();
        ((pfn_attach)phong_proc("glAttachShader"))(phong_prog, phong_compile(0x8B31, phong_vs));
        ((pfn_attach)phong_proc("glAttachShader"))(phong_prog, phong_compile(0x8B30, phong_fs));
        ((pfn_uint)phong_proc("glLinkProgram"))(phong_prog);
        GLint ok = 0;
        ((pfn_get_iv)phong_proc("glGetProgramiv"))(phong_prog, 0x8B82 /* GL_LINK_STATUS */, &ok);
        if (!ok) { fprintf(stderr, "phong.h: link failed\n"); exit(2); }
    }
    ((pfn_uint)phong_proc("glUseProgram"))(phong_prog);
    char name[16];
    for (int i = 0; i < 8; i++) {
        snprintf(name, sizeof name, "u_light[%d]", i);
        phong_uniform(name, glIsEnabled(GL_LIGHT0 + i));
    }
    GLint v;
    glGetIntegerv(GL_LIGHT_MODEL_LOCAL_VIEWER, &v); phong_uniform("u_local_viewer", v);
    glGetIntegerv(GL_LIGHT_MODEL_TWO_SIDE, &v); phong_uniform("u_two_side", v);
    glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &v); phong_uniform("u_separate", v == GL_SEPARATE_SPECULAR_COLOR);
    phong_uniform("u_normalize", glIsEnabled(GL_NORMALIZE));
    phong_uniform("u_cm", glIsEnabled(GL_COLOR_MATERIAL));
    glGetIntegerv(GL_COLOR_MATERIAL_FACE, &v);
    phong_uniform("u_cm_face", v == GL_FRONT ? 1 : v == GL_BACK ? 2 : 3);
    glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, &v);
    phong_uniform("u_cm_mode", v == GL_AMBIENT ? 1 : v == GL_DIFFUSE ? 2 : v == GL_AMBIENT_AND_DIFFUSE ? 3 : v == GL_SPECULAR ? 4 : 5);
}

/* For points and lines: GL_PHONG_WIN on fixedgl, plain smooth shading on Mesa. */
static void phong_on_fixed(void) {
    if (phong_native()) glShadeModel(GL_PHONG_WIN);
    else glShadeModel(GL_SMOOTH);
}

static void phong_off(void) {
    if (!phong_native() && phong_prog) ((pfn_uint)phong_proc("glUseProgram"))(0);
    glShadeModel(GL_SMOOTH);
}

/* A lat/long sphere of radius r with `slices` × `stacks` quads drawn as triangle strips. */
static void phong_sphere(float r, int slices, int stacks) {
    for (int i = 0; i < stacks; i++) {
        float t0 = (float)M_PI * i / stacks - (float)M_PI / 2, t1 = (float)M_PI * (i + 1) / stacks - (float)M_PI / 2;
        glBegin(GL_TRIANGLE_STRIP);
        for (int j = 0; j <= slices; j++) {
            float p = 2 * (float)M_PI * j / slices;
            float x0 = cosf(t0) * cosf(p), y0 = sinf(t0), z0 = cosf(t0) * sinf(p);
            float x1 = cosf(t1) * cosf(p), y1 = sinf(t1), z1 = cosf(t1) * sinf(p);
            glNormal3f(x1, y1, z1); glVertex3f(r * x1, r * y1, r * z1);
            glNormal3f(x0, y0, z0); glVertex3f(r * x0, r * y0, r * z0);
        }
        glEnd();
    }
}

/* Standard view: 96×96 frustum looking down -z at the origin from z = 4. */
static void phong_view(void) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 2, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -4);
    glClearColor(0.05f, 0.05f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
}
#endif
