/* Textured per-pixel Phong shading for the tex_phong_* cases: GL_WIN_phong_shading on fixedgl
 * lights each fragment, then textures it (GL_MODULATE, unit 0), then adds the separate specular
 * colour. On Mesa the reference is phong.h's GLSL program with the lit colour modulated by
 * texture2DProj(unit 0, gl_TexCoord[0]) (the projective lookup the fixed-function shader makes)
 * before the specular sum. */
#ifndef FIXEDGL_TEX_PHONG_H
#define FIXEDGL_TEX_PHONG_H
#include "phong.h"

static char *tex_phong_replace(const char *src, const char *marker, const char *with) {
    const char *at = strstr(src, marker);
    if (!at) { fprintf(stderr, "tex_phong.h: marker missing\n"); exit(2); }
    size_t n = (size_t)(at - src);
    char *out = malloc(n + strlen(with) + 1);
    memcpy(out, src, n);
    strcpy(out + n, with);
    return out;
}

static void tex_phong_on(void) {
    if (!phong_native() && glIsEnabled(GL_LIGHTING) && !phong_prog) {
        char *vs = tex_phong_replace(phong_vs, "  gl_Position = ftransform();\n",
                                     "  gl_Position = ftransform();\n  gl_TexCoord[0] = gl_MultiTexCoord0;\n}\n");
        char *fs = tex_phong_replace(phong_fs, "void main() {\n",
                                     "uniform sampler2D u_tex;\n"
                                     "void main() {\n"
                                     "  vec4 pri; vec3 sec;\n"
                                     "  face(u_two_side && !gl_FrontFacing, pri, sec);\n"
                                     "  vec4 t = texture2DProj(u_tex, gl_TexCoord[0]);\n"
                                     "  vec4 c = pri * t;\n"
                                     "  gl_FragColor = clamp(vec4(c.rgb + sec, c.a), 0.0, 1.0);\n"
                                     "}\n");
        phong_prog = ((pfn_create_program)phong_proc("glCreateProgram"))();
        ((pfn_attach)phong_proc("glAttachShader"))(phong_prog, phong_compile(0x8B31, vs));
        ((pfn_attach)phong_proc("glAttachShader"))(phong_prog, phong_compile(0x8B30, fs));
        ((pfn_uint)phong_proc("glLinkProgram"))(phong_prog);
        GLint ok = 0;
        ((pfn_get_iv)phong_proc("glGetProgramiv"))(phong_prog, 0x8B82 /* GL_LINK_STATUS */, &ok);
        if (!ok) { fprintf(stderr, "tex_phong.h: link failed\n"); exit(2); }
        free(vs); free(fs);
    }
    phong_on();
}

/* A lat/long sphere of radius r with texture coordinates (u, v) = (j/slices·reps, i/stacks). */
static void tex_phong_sphere(float r, int slices, int stacks, float reps) {
    for (int i = 0; i < stacks; i++) {
        float t0 = (float)M_PI * i / stacks - (float)M_PI / 2, t1 = (float)M_PI * (i + 1) / stacks - (float)M_PI / 2;
        glBegin(GL_TRIANGLE_STRIP);
        for (int j = 0; j <= slices; j++) {
            float p = 2 * (float)M_PI * j / slices;
            float x0 = cosf(t0) * cosf(p), y0 = sinf(t0), z0 = cosf(t0) * sinf(p);
            float x1 = cosf(t1) * cosf(p), y1 = sinf(t1), z1 = cosf(t1) * sinf(p);
            glNormal3f(x1, y1, z1); glTexCoord2f(reps * j / slices + 0.013f, (float)(i + 1) / stacks + 0.021f); glVertex3f(r * x1, r * y1, r * z1);
            glNormal3f(x0, y0, z0); glTexCoord2f(reps * j / slices + 0.013f, (float)i / stacks + 0.021f); glVertex3f(r * x0, r * y0, r * z0);
        }
        glEnd();
    }
}
#endif
