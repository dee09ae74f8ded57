/* EGL 1.5 behaviour on the surfaceless platform: errors, pbuffers, contexts, shared display
 * lists, surfaceless make-current, deferred destruction. Prints one line per fact; the test
 * runs it on Mesa's EGL and on fixedgl's and requires the same output. */
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <stdio.h>
#include <string.h>

#define ERR(what) printf("%s: 0x%x\n", what, eglGetError())

static int has(const char *list, const char *name)
{
    const char *p = list;
    size_t n = strlen(name);
    while (p && (p = strstr(p, name))) {
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == 0))
            return 1;
        p += n;
    }
    return 0;
}

static void probe(const char *what, int x, int y)
{
    GLubyte px[4] = {0};
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    printf("%s: %d %d %d\n", what, px[0], px[1], px[2]);
}

int main(void)
{
    ERR("initial error");
    printf("initialize no display: %d\n", eglInitialize(EGL_NO_DISPLAY, NULL, NULL));
    ERR("  error");
    const char *client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    printf("client: platform_base %d surfaceless %d\n", has(client, "EGL_EXT_platform_base"),
           has(client, "EGL_MESA_platform_surfaceless"));
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    EGLDisplay dpy = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    printf("display: %d\n", dpy != EGL_NO_DISPLAY);
    EGLint n = -1;
    printf("choose before initialize: %d\n", eglChooseConfig(dpy, NULL, NULL, 0, &n));
    ERR("  error");
    EGLint major = 0, minor = 0;
    EGLBoolean ok = eglInitialize(dpy, &major, &minor);
    printf("initialize: %d version %d.%d\n", ok, major, minor);
    const char *ext = eglQueryString(dpy, EGL_EXTENSIONS);
    printf("create_context %d surfaceless_context %d\n", has(ext, "EGL_KHR_create_context"),
           has(ext, "EGL_KHR_surfaceless_context"));
    printf("client apis has OpenGL: %d\n", has(eglQueryString(dpy, EGL_CLIENT_APIS), "OpenGL"));
    printf("query bad name: %d\n", eglQueryString(dpy, 0x1234) != NULL);
    ERR("  error");

    const EGLint want[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                           EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
                           EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8, EGL_NONE};
    EGLConfig cfg;
    ok = eglChooseConfig(dpy, want, &cfg, 1, &n);
    printf("choose: %d found %d\n", ok, n > 0);
    EGLint v;
    eglGetConfigAttrib(dpy, cfg, EGL_RED_SIZE, &v);
    printf("  red >= 8: %d\n", v >= 8);
    eglGetConfigAttrib(dpy, cfg, EGL_DEPTH_SIZE, &v);
    printf("  depth >= 24: %d\n", v >= 24);
    eglGetConfigAttrib(dpy, cfg, EGL_STENCIL_SIZE, &v);
    printf("  stencil: %d\n", v);
    eglGetConfigAttrib(dpy, cfg, EGL_SURFACE_TYPE, &v);
    printf("  pbuffer bit: %d\n", (v & EGL_PBUFFER_BIT) != 0);
    printf("config attrib bad name: %d\n", eglGetConfigAttrib(dpy, cfg, 0x1234, &v));
    ERR("  error");
    const EGLint bad[] = {0x1234, 1, EGL_NONE};
    printf("choose bad attribute: %d\n", eglChooseConfig(dpy, bad, &cfg, 1, &n));
    ERR("  error");
    printf("choose null count: %d\n", eglChooseConfig(dpy, want, &cfg, 1, NULL));
    ERR("  error");
    const EGLint window[] = {EGL_SURFACE_TYPE, EGL_WINDOW_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    ok = eglChooseConfig(dpy, window, NULL, 0, &n);
    printf("choose window bit: %d count %d\n", ok, n);
    eglChooseConfig(dpy, want, &cfg, 1, &n);

    printf("bind OpenGL: %d\n", eglBindAPI(EGL_OPENGL_API));
    printf("query api is OpenGL: %d\n", eglQueryAPI() == EGL_OPENGL_API);
    printf("bind bad api: %d\n", eglBindAPI(0x1234));
    ERR("  error");
    const EGLint v13[] = {EGL_CONTEXT_MAJOR_VERSION, 1, EGL_CONTEXT_MINOR_VERSION, 3, EGL_NONE};
    EGLContext a = eglCreateContext(dpy, cfg, EGL_NO_CONTEXT, v13);
    printf("context 1.3: %d\n", a != EGL_NO_CONTEXT);
    EGLContext b = eglCreateContext(dpy, cfg, a, NULL);
    printf("context sharing: %d\n", b != EGL_NO_CONTEXT);
    EGLContext c = eglCreateContext(dpy, cfg, EGL_NO_CONTEXT, NULL);
    printf("context bad attribute: %d", eglCreateContext(dpy, cfg, EGL_NO_CONTEXT, bad) != EGL_NO_CONTEXT);
    ERR("  error");
    printf("context bad config: %d", eglCreateContext(dpy, (EGLConfig)0x7777, EGL_NO_CONTEXT, NULL) != EGL_NO_CONTEXT);
    ERR("  error");
    printf("context bad share: %d", eglCreateContext(dpy, cfg, (EGLContext)0x7777, NULL) != EGL_NO_CONTEXT);
    ERR("  error");
    const EGLint badver[] = {EGL_CONTEXT_MAJOR_VERSION, 1, EGL_CONTEXT_MINOR_VERSION, 7, EGL_NONE};
    printf("context version 1.7: %d", eglCreateContext(dpy, cfg, EGL_NO_CONTEXT, badver) != EGL_NO_CONTEXT);
    ERR("  error");

    const EGLint size[] = {EGL_WIDTH, 32, EGL_HEIGHT, 16, EGL_NONE};
    EGLSurface pb = eglCreatePbufferSurface(dpy, cfg, size);
    EGLSurface pb2 = eglCreatePbufferSurface(dpy, cfg, size);
    printf("pbuffers: %d %d\n", pb != EGL_NO_SURFACE, pb2 != EGL_NO_SURFACE);
    eglQuerySurface(dpy, pb, EGL_WIDTH, &v);
    printf("  width %d", v);
    eglQuerySurface(dpy, pb, EGL_HEIGHT, &v);
    printf(" height %d\n", v);
    printf("pbuffer bad attribute: %d", eglCreatePbufferSurface(dpy, cfg, bad) != EGL_NO_SURFACE);
    ERR("  error");
    const EGLint neg[] = {EGL_WIDTH, -1, EGL_NONE};
    printf("pbuffer negative width: %d", eglCreatePbufferSurface(dpy, cfg, neg) != EGL_NO_SURFACE);
    ERR("  error");
    printf("query surface bad attribute: %d", eglQuerySurface(dpy, pb, 0x1234, &v));
    ERR("  error");

    printf("make current draw only: %d", eglMakeCurrent(dpy, pb, EGL_NO_SURFACE, a));
    ERR("  error");
    printf("make current no context with surfaces: %d", eglMakeCurrent(dpy, pb, pb, EGL_NO_CONTEXT));
    ERR("  error");
    printf("make current bad surface: %d", eglMakeCurrent(dpy, (EGLSurface)0x7777, (EGLSurface)0x7777, a));
    ERR("  error");
    printf("make current: %d\n", eglMakeCurrent(dpy, pb, pb, a));
    printf("  current context/draw/read/display: %d %d %d %d\n", eglGetCurrentContext() == a,
           eglGetCurrentSurface(EGL_DRAW) == pb, eglGetCurrentSurface(EGL_READ) == pb,
           eglGetCurrentDisplay() == dpy);
    printf("current surface bad name: %d", eglGetCurrentSurface(0x1234) != EGL_NO_SURFACE);
    ERR("  error");
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    printf("  viewport %d %d %d %d\n", vp[0], vp[1], vp[2], vp[3]);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    probe("  cleared", 5, 5);
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glColor3f(0, 1, 0);
    glBegin(GL_QUADS);
    glVertex2f(-1, -1); glVertex2f(1, -1); glVertex2f(1, 1); glVertex2f(-1, 1);
    glEnd();
    glEndList();
    printf("swap current pbuffer: %d\n", eglSwapBuffers(dpy, pb));
    printf("swap other pbuffer: %d", eglSwapBuffers(dpy, pb2));
    ERR("  error");
    printf("swap interval: %d\n", eglSwapInterval(dpy, 1));
    eglQueryContext(dpy, a, EGL_CONTEXT_CLIENT_TYPE, &v);
    printf("query context client type OpenGL: %d\n", v == EGL_OPENGL_API);
    printf("query context bad attribute: %d", eglQueryContext(dpy, a, 0x1234, &v));
    ERR("  error");
    printf("destroy a surface not bound: %d\n", eglDestroySurface(dpy, pb2));

    printf("make current b on pb: %d\n", eglMakeCurrent(dpy, pb, pb, b));
    printf("  shared list: %d\n", glIsList(list));
    glCallList(list);
    probe("  drawn by the shared list", 5, 5);
    printf("make current c surfaceless: %d\n", eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, c));
    printf("  unshared list: %d\n", glIsList(list));
    printf("  current draw: %d\n", eglGetCurrentSurface(EGL_DRAW) == EGL_NO_SURFACE);

    printf("make current a: %d\n", eglMakeCurrent(dpy, pb, pb, a));
    printf("destroy current context: %d\n", eglDestroyContext(dpy, a));
    printf("  still current: %d\n", eglGetCurrentContext() == a);
    printf("  destroyed handle: %d", eglMakeCurrent(dpy, pb, pb, a));
    ERR("  error");
    printf("release: %d\n", eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));
    printf("  current: %d\n", eglGetCurrentContext() != EGL_NO_CONTEXT);
    printf("destroy twice: %d", eglDestroyContext(dpy, a));
    ERR("  error");
    printf("wait client: %d\n", eglWaitClient());
    printf("terminate: %d\n", eglTerminate(dpy));
    printf("query after terminate: %d", eglQueryString(dpy, EGL_VENDOR) != NULL);
    ERR("  error");
    printf("release after terminate: %d\n", eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));
    printf("release thread: %d\n", eglReleaseThread());
    return 0;
}
