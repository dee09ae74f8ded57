/* GLX 1.4 behaviour: visuals and FBConfigs, contexts sharing display lists, make-current and
 * the current-state queries, windows (what glXSwapBuffers shows), GLX pixmaps, pbuffers,
 * glXUseXFont's lists and the X errors of bad calls. One line per fact; the test runs it on
 * Mesa's GLX and on fixedgl's under the same Xvfb and requires the same output up to the line
 * "--- fixedgl only", after which come facts Mesa's direct contexts do not provide
 * (glXCopyContext) or that differ by design (GL versions above 1.5), checked against GLX. */
#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>
#include <string.h>

static int last_error = -1, error_base;

static int handler(Display *d, XErrorEvent *e)
{
    (void)d;
    last_error = e->error_code;
    return 0;
}

static void x_error(Display *dpy, const char *what)
{
    XSync(dpy, False);
    if (last_error < 0)
        printf("%s: no X error\n", what);
    else if (last_error >= error_base && error_base > 0)
        printf("%s: GLX error %d\n", what, last_error - error_base);
    else
        printf("%s: X error %d\n", what, last_error);
    last_error = -1;
}

static void pixel(Display *dpy, Drawable d, int x, int y, const char *what)
{
    XImage *img = XGetImage(dpy, d, x, y, 1, 1, AllPlanes, ZPixmap);
    if (!img) {
        printf("%s: no image\n", what);
        return;
    }
    unsigned long p = XGetPixel(img, 0, 0);
    printf("%s: %lu %lu %lu\n", what, (p >> 16) & 0xff, (p >> 8) & 0xff, p & 0xff);
    XDestroyImage(img);
}

static void gl_pixel(int x, int y, const char *what)
{
    GLubyte p[4] = {0};
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    printf("%s: %d %d %d\n", what, p[0], p[1], p[2]);
}

int main(void)
{
    Display *dpy = XOpenDisplay(NULL);
    if (!dpy)
        return 2;
    int scr = DefaultScreen(dpy), ev, maj = 0, min = 0;
    XSetErrorHandler(handler);
    printf("query extension: %d\n", glXQueryExtension(dpy, &error_base, &ev));
    printf("version: %d", glXQueryVersion(dpy, &maj, &min));
    printf(" %d.%d\n", maj, min);
    const char *ext = glXQueryExtensionsString(dpy, scr);
    printf("ARB_create_context %d ARB_get_proc_address %d\n", strstr(ext, "GLX_ARB_create_context") != NULL,
           strstr(ext, "GLX_ARB_get_proc_address") != NULL);

    int dbl[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 1, GLX_DEPTH_SIZE, 16, None};
    XVisualInfo *vi = glXChooseVisual(dpy, scr, dbl);
    printf("choose visual rgba double depth: %d\n", vi != NULL);
    int v;
    glXGetConfig(dpy, vi, GLX_RGBA, &v);
    printf("  rgba %d", v);
    glXGetConfig(dpy, vi, GLX_DOUBLEBUFFER, &v);
    printf(" double %d", v);
    glXGetConfig(dpy, vi, GLX_DEPTH_SIZE, &v);
    printf(" depth>=16 %d", v >= 16);
    glXGetConfig(dpy, vi, GLX_RED_SIZE, &v);
    printf(" red %d\n", v);
    printf("  bad attribute: %d\n", glXGetConfig(dpy, vi, 0x7777, &v));
    int single[] = {GLX_RGBA, GLX_RED_SIZE, 1, None};
    XVisualInfo *svi = glXChooseVisual(dpy, scr, single);
    glXGetConfig(dpy, svi, GLX_DOUBLEBUFFER, &v);
    printf("choose visual rgba: %d double %d\n", svi != NULL, v);
    int ci[] = {GLX_BUFFER_SIZE, 8, None};
    printf("choose color index visual: %d\n", glXChooseVisual(dpy, scr, ci) != NULL);

    int n = 0;
    GLXFBConfig *all = glXGetFBConfigs(dpy, scr, &n);
    printf("fbconfigs: %d\n", all != NULL && n > 0);
    XFree(all);
    int fbattr[] = {GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT | GLX_PBUFFER_BIT, GLX_RENDER_TYPE, GLX_RGBA_BIT,
                    GLX_DOUBLEBUFFER, True, GLX_RED_SIZE, 8, GLX_DEPTH_SIZE, 24, None};
    GLXFBConfig *fbs = glXChooseFBConfig(dpy, scr, fbattr, &n);
    printf("choose fbconfig: %d\n", fbs != NULL && n > 0);
    GLXFBConfig fb = fbs[0];
    XFree(fbs);
    glXGetFBConfigAttrib(dpy, fb, GLX_DOUBLEBUFFER, &v);
    printf("  double %d", v);
    glXGetFBConfigAttrib(dpy, fb, GLX_DEPTH_SIZE, &v);
    printf(" depth>=24 %d", v >= 24);
    glXGetFBConfigAttrib(dpy, fb, GLX_DRAWABLE_TYPE, &v);
    printf(" window+pbuffer %d", (v & (GLX_WINDOW_BIT | GLX_PBUFFER_BIT)) == (GLX_WINDOW_BIT | GLX_PBUFFER_BIT));
    glXGetFBConfigAttrib(dpy, fb, GLX_RENDER_TYPE, &v);
    printf(" rgba %d\n", (v & GLX_RGBA_BIT) != 0);
    printf("  bad attribute: %d\n", glXGetFBConfigAttrib(dpy, fb, 0x7777, &v));
    int fbid;
    glXGetFBConfigAttrib(dpy, fb, GLX_FBCONFIG_ID, &fbid);
    XVisualInfo *fvi = glXGetVisualFromFBConfig(dpy, fb);
    printf("visual from fbconfig: %d\n", fvi != NULL);

    XSetWindowAttributes swa;
    swa.colormap = XCreateColormap(dpy, RootWindow(dpy, scr), fvi->visual, AllocNone);
    swa.border_pixel = 0;
    swa.event_mask = ExposureMask | StructureNotifyMask;
    Window win = XCreateWindow(dpy, RootWindow(dpy, scr), 0, 0, 64, 48, 0, fvi->depth, InputOutput,
                               fvi->visual, CWColormap | CWBorderPixel | CWEventMask, &swa);
    XMapWindow(dpy, win);
    XEvent e;
    do
        XNextEvent(dpy, &e);
    while (e.type != Expose);

    GLXContext a = glXCreateNewContext(dpy, fb, GLX_RGBA_TYPE, NULL, True);
    GLXContext b = glXCreateNewContext(dpy, fb, GLX_RGBA_TYPE, a, True);
    GLXContext c = glXCreateNewContext(dpy, fb, GLX_RGBA_TYPE, NULL, True);
    printf("contexts: %d %d %d\n", a != NULL, b != NULL, c != NULL);
    glXQueryContext(dpy, a, GLX_FBCONFIG_ID, &v);
    printf("  query context fbconfig id: %d\n", v == fbid);
    printf("make context current: %d\n", glXMakeContextCurrent(dpy, win, win, a));
    printf("  current context/draw/read/display: %d %d %d %d\n", glXGetCurrentContext() == a,
           glXGetCurrentDrawable() == win, glXGetCurrentReadDrawable() == win, glXGetCurrentDisplay() == dpy);
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    printf("  viewport %d %d %d %d\n", vp[0], vp[1], vp[2], vp[3]);
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glXSwapBuffers(dpy, win);
    glXWaitGL();
    glXWaitX();
    pixel(dpy, win, 10, 10, "  window after swap");
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glColor3f(1, 1, 0);
    glRectf(-1, -1, 1, 1);
    glEndList();
    printf("make b current: %d\n", glXMakeCurrent(dpy, win, b));
    printf("  shared list: %d\n", glIsList(list));
    glCallList(list);
    gl_pixel(3, 3, "  drawn by the shared list");
    printf("make c current: %d\n", glXMakeCurrent(dpy, win, c));
    printf("  unshared list: %d\n", glIsList(list));

    Font font = XLoadFont(dpy, "fixed");
    glXUseXFont(font, 32, 96, 1000);
    printf("use x font: lists %d %d\n", glIsList(1000 + 'A' - 32), glIsList(1000 + 95));
    XUnloadFont(dpy, font);

    GLXContext d = glXCreateContext(dpy, svi, NULL, True);
    Pixmap pm = XCreatePixmap(dpy, RootWindow(dpy, scr), 16, 16, svi->depth);
    GLXPixmap gpm = glXCreateGLXPixmap(dpy, svi, pm);
    printf("glx pixmap: %d\n", gpm != None);
    printf("make current on pixmap: %d\n", glXMakeCurrent(dpy, gpm, d));
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    glXWaitGL();
    pixel(dpy, pm, 4, 4, "  pixmap after glFinish");

    int pba[] = {GLX_PBUFFER_WIDTH, 40, GLX_PBUFFER_HEIGHT, 20, None};
    GLXPbuffer pb = glXCreatePbuffer(dpy, fb, pba);
    printf("pbuffer: %d\n", pb != None);
    unsigned int w = 0, h = 0;
    glXQueryDrawable(dpy, pb, GLX_WIDTH, &w);
    glXQueryDrawable(dpy, pb, GLX_HEIGHT, &h);
    printf("  size %u %u\n", w, h);
    printf("make a current on pbuffer: %d\n", glXMakeContextCurrent(dpy, pb, pb, a));
    glGetIntegerv(GL_VIEWPORT, vp);
    printf("  viewport kept %d %d %d %d\n", vp[0], vp[1], vp[2], vp[3]);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    gl_pixel(2, 2, "  pbuffer cleared");
    printf("make a current on the window again: %d\n", glXMakeContextCurrent(dpy, win, win, a));
    gl_pixel(2, 2, "  the window's back buffer kept");

    printf("release: %d\n", glXMakeCurrent(dpy, None, NULL));
    printf("  current context: %d\n", glXGetCurrentContext() != NULL);
    printf("make current no context: %d\n", glXMakeCurrent(dpy, win, NULL));
    x_error(dpy, "  error");
    glXQueryDrawable(dpy, win + 1000, GLX_WIDTH, &w);
    x_error(dpy, "query drawable of a non-GLX drawable");
    glXDestroyPbuffer(dpy, pb);
    glXDestroyGLXPixmap(dpy, gpm);
    glXDestroyContext(dpy, b);
    glXDestroyContext(dpy, c);
    glXDestroyContext(dpy, d);
    printf("proc address glVertex3f: %d\n", glXGetProcAddressARB((const GLubyte *)"glVertex3f") != NULL);

    printf("--- fixedgl only\n");
    glXMakeCurrent(dpy, win, a);
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glEnable(GL_CULL_FACE);
    GLXContext copy = glXCreateNewContext(dpy, fb, GLX_RGBA_TYPE, NULL, True);
    glXCopyContext(dpy, a, copy, GL_COLOR_BUFFER_BIT);
    glXMakeCurrent(dpy, win, copy);
    GLfloat cc[4];
    glGetFloatv(GL_COLOR_CLEAR_VALUE, cc);
    printf("copy context colour-buffer bit: clear colour %.2f %.2f %.2f %.2f cull face %d\n", cc[0], cc[1],
           cc[2], cc[3], glIsEnabled(GL_CULL_FACE));
    glXCopyContext(dpy, a, copy, GL_ALL_ATTRIB_BITS);
    x_error(dpy, "copy to the current context");
    PFNGLXCREATECONTEXTATTRIBSARBPROC create =
        (PFNGLXCREATECONTEXTATTRIBSARBPROC)glXGetProcAddressARB((const GLubyte *)"glXCreateContextAttribsARB");
    int v15[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 1, GLX_CONTEXT_MINOR_VERSION_ARB, 5, None};
    int v32[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 3, GLX_CONTEXT_MINOR_VERSION_ARB, 2, None};
    printf("create context attribs 1.5: %d\n", create(dpy, fb, NULL, True, v15) != NULL);
    printf("create context attribs 3.2: %d\n", create(dpy, fb, NULL, True, v32) != NULL);
    x_error(dpy, "  error");
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, copy);
    glXDestroyContext(dpy, a);
    XCloseDisplay(dpy);
    return 0;
}
