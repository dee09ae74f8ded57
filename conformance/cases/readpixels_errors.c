/* clause: GL 2.1 §4.3.2, §2.5 glReadPixels errors in Mesa's order: negative sizes, bad format/type, mismatched packed types, GL_COLOR_INDEX on an RGBA context (INVALID_OPERATION), integer formats from a normalized buffer, missing depth/stencil, READ_BUFFER NONE, inside glBegin/glEnd, in feedback/select mode (reads still work); docs/mesa-findings.md "Pixel path" §7 */
#include "pixel.h"
static GLubyte data[1024];
static void t(const char *what, GLsizei w, GLsizei h, GLenum f, GLenum ty) { memset(data, 0xab, 16); glReadPixels(0, 0, w, h, f, ty, data); GLenum e = glGetError(); while (glGetError()) ; printf("%-36s %s %02x\n", what, px_err_name(e), data[0]); }
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    glClearColor(0.5f, 0.25f, 0.75f, 1); px_clear(); glClearColor(0.5f, 0.25f, 0.75f, 1); glClear(GL_COLOR_BUFFER_BIT);
    t("w -1", -1, 1, GL_RGBA, GL_UNSIGNED_BYTE); t("h -1, bad format", 1, -1, 0x1234, GL_UNSIGNED_BYTE);
    t("0x0", 0, 0, GL_RGBA, GL_UNSIGNED_BYTE); t("0x0 bad type", 0, 0, GL_RGBA, 0x1234);
    t("format 0x1234", 1, 1, 0x1234, GL_UNSIGNED_BYTE); t("type 0x1234", 1, 1, GL_RGBA, 0x1234);
    t("COLOR_INDEX", 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE); t("COLOR_INDEX BITMAP", 1, 1, GL_COLOR_INDEX, GL_BITMAP);
    t("RGBA BITMAP", 1, 1, GL_RGBA, GL_BITMAP); /* STENCIL_INDEX/BITMAP never returns on Mesa */
    t("RGB 4_4_4_4", 1, 1, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4); t("RGBA 3_3_2", 1, 1, GL_RGBA, GL_UNSIGNED_BYTE_3_3_2);
    t("ABGR 5_5_5_1", 1, 1, 0x8000, GL_UNSIGNED_SHORT_5_5_5_1); t("RGBA 10F_11F_11F_REV", 1, 1, GL_RGBA, 0x8C3B);
    t("DEPTH_COMPONENT 24_8", 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT_24_8); t("DEPTH_STENCIL FLOAT", 1, 1, GL_DEPTH_STENCIL, GL_FLOAT);
    t("RGBA_INTEGER", 1, 1, 0x8D99, GL_UNSIGNED_BYTE); t("RGB_INTEGER FLOAT", 1, 1, 0x8D98, GL_FLOAT);
    t("GL_DOUBLE", 1, 1, GL_RGBA, GL_DOUBLE);
    glBegin(GL_POINTS); t("inside Begin/End", 1, 1, GL_RGBA, GL_UNSIGNED_BYTE); glEnd();
    GLuint sel[8]; glSelectBuffer(8, sel); glRenderMode(GL_SELECT);
    t("in GL_SELECT mode", 1, 1, GL_RGBA, GL_UNSIGNED_BYTE); glRenderMode(GL_RENDER);
    GLfloat fb[8]; glFeedbackBuffer(8, GL_2D, fb); glRenderMode(GL_FEEDBACK);
    t("in GL_FEEDBACK mode", 1, 1, GL_RGBA, GL_UNSIGNED_BYTE); printf("feedback values: %d\n", glRenderMode(GL_RENDER));
    OSMesaContext c2 = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    static unsigned char buf2[16 * 16 * 4];
    OSMesaMakeCurrent(c2, buf2, GL_UNSIGNED_BYTE, 16, 16);
    t("no depth buffer: DEPTH_COMPONENT", 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT); t("no stencil buffer: STENCIL_INDEX", 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE);
    t("no buffers: DEPTH_STENCIL", 1, 1, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8); t("no depth, bad type", 1, 1, GL_DEPTH_COMPONENT, 0x1234);
    OSMesaMakeCurrent(case_ctx, case_buf, GL_UNSIGNED_BYTE, case_w, case_h);
    OSMesaDestroyContext(c2);
    return case_finish();
}
