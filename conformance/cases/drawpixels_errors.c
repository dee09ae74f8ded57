/* clause: GL 2.1 §3.6.4, §2.5 glDrawPixels errors in Mesa's order: negative sizes (INVALID_VALUE), bad format or type (INVALID_ENUM), format/type mismatches and packed types with the wrong format (INVALID_OPERATION), integer formats, missing depth or stencil buffers, inside glBegin/glEnd, an invalid raster position (no error, nothing drawn), feedback mode token; docs/mesa-findings.md "Pixel path" §7 */
#include "pixel.h"
static GLubyte data[256];
static void t(const char *what, GLsizei w, GLsizei h, GLenum f, GLenum ty) { glWindowPos2i(1, 1); glDrawPixels(w, h, f, ty, data); px_err(what); }
int main(int argc, char **argv) {
    case_begin(argc, argv, 16, 16);
    px_clear();
    t("w -1", -1, 1, GL_RGBA, GL_UNSIGNED_BYTE); t("h -1", 1, -1, GL_RGBA, GL_UNSIGNED_BYTE);
    t("w -1 with a bad format", -1, 1, 0x1234, GL_UNSIGNED_BYTE);
    t("0x0", 0, 0, GL_RGBA, GL_UNSIGNED_BYTE); t("0x0 bad format", 0, 0, 0x1234, GL_UNSIGNED_BYTE);
    t("format 0x1234", 1, 1, 0x1234, GL_UNSIGNED_BYTE); t("type 0x1234", 1, 1, GL_RGBA, 0x1234);
    t("GL_BITMAP with RGBA", 1, 1, GL_RGBA, GL_BITMAP); t("GL_BITMAP with DEPTH_COMPONENT", 1, 1, GL_DEPTH_COMPONENT, GL_BITMAP);
    t("5_6_5 with RGBA", 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5); t("4_4_4_4 with RGB", 1, 1, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4);
    t("8_8_8_8 with ABGR", 1, 1, 0x8000, GL_UNSIGNED_INT_8_8_8_8); t("5_5_5_1 with ABGR", 1, 1, 0x8000, GL_UNSIGNED_SHORT_5_5_5_1);
    t("10F_11F_11F_REV with RGBA", 1, 1, GL_RGBA, 0x8C3B); t("5_9_9_9_REV with BGR", 1, 1, GL_BGR, 0x8C3E);
    t("DEPTH_STENCIL with UNSIGNED_INT", 1, 1, GL_DEPTH_STENCIL, GL_UNSIGNED_INT);
    t("LUMINANCE with 3_3_2", 1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE_3_3_2);
    t("RGBA_INTEGER", 1, 1, 0x8D99, GL_UNSIGNED_BYTE); t("RED_INTEGER with FLOAT", 1, 1, 0x8D94, GL_FLOAT);
    t("COLOR_INDEX with 3_3_2", 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE_3_3_2);
    t("GL_DOUBLE", 1, 1, GL_RGBA, GL_DOUBLE);
    glBegin(GL_POINTS); glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, data); glEnd(); px_err("inside Begin/End");
    glBegin(GL_POINTS); glDrawPixels(-1, 1, 0x1234, GL_UNSIGNED_BYTE, data); glEnd(); px_err("inside Begin/End, bad arguments");
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glRasterPos3f(0, 0, 2); memset(data, 255, sizeof data);
    glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, data); px_err("invalid raster position");
    glDrawPixels(4, 4, 0x1234, GL_UNSIGNED_BYTE, data); px_err("invalid raster position, bad format");
    px_print_rgba("nothing drawn", 8, 8);
    /* A context without depth and stencil buffers. */
    OSMesaContext c2 = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    static unsigned char buf2[16 * 16 * 4];
    OSMesaMakeCurrent(c2, buf2, GL_UNSIGNED_BYTE, 16, 16);
    glWindowPos2i(1, 1);
    glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, data); px_err("no depth buffer: DEPTH_COMPONENT");
    glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, data); px_err("no stencil buffer: STENCIL_INDEX");
    glDrawPixels(1, 1, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, data); px_err("neither: DEPTH_STENCIL");
    glDrawPixels(1, 1, GL_DEPTH_COMPONENT, 0x1234, data); px_err("no depth buffer, bad type");
    OSMesaMakeCurrent(case_ctx, case_buf, GL_UNSIGNED_BYTE, case_w, case_h);
    OSMesaDestroyContext(c2);
    return case_finish();
}
