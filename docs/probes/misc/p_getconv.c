/* glGet conversions: stencil masks, colours and matrices through glGetIntegerv/Booleanv,
 * GL_CURRENT_NORMAL, depth range / clear depth, as Mesa 22.3.6 answers them. */
#include "pr.h"
static void pi(const char *tag, GLenum pname, int n) {
    GLint v[16]; for (int i = 0; i < 16; i++) v[i] = 0x5a5a5a5a;
    glGetIntegerv(pname, v); printf("%s int:", tag); for (int i = 0; i < n; i++) printf(" %d", v[i]);
    GLboolean b[16]; memset(b, 0x5a, 16); glGetBooleanv(pname, b); printf(" | bool:"); for (int i = 0; i < n; i++) printf(" %d", b[i]);
    GLfloat f[16]; glGetFloatv(pname, f); printf(" | float:"); for (int i = 0; i < n; i++) printf(" %.9g", f[i]);
    GLdouble d[16]; glGetDoublev(pname, d); printf(" | double:"); for (int i = 0; i < n; i++) printf(" %.17g", d[i]);
    printf("\n");
}
int main(void) {
    ctx_open(8, 8);
    pi("initial STENCIL_VALUE_MASK", GL_STENCIL_VALUE_MASK, 1);
    pi("initial STENCIL_WRITEMASK", GL_STENCIL_WRITEMASK, 1);
    pi("initial STENCIL_BACK_VALUE_MASK", GL_STENCIL_BACK_VALUE_MASK, 1);
    pi("initial STENCIL_BACK_WRITEMASK", GL_STENCIL_BACK_WRITEMASK, 1);
    glStencilMask(0x1FF); glStencilFunc(GL_ALWAYS, 300, 0xABCDEF12);
    pi("StencilMask(0x1FF) WRITEMASK", GL_STENCIL_WRITEMASK, 1);
    pi("StencilFunc(mask 0xABCDEF12) VALUE_MASK", GL_STENCIL_VALUE_MASK, 1);
    pi("StencilFunc(ref 300) REF", GL_STENCIL_REF, 1);
    glStencilFunc(GL_ALWAYS, -5, 0); pi("StencilFunc(ref -5) REF", GL_STENCIL_REF, 1);
    glStencilMask(0); pi("StencilMask(0)", GL_STENCIL_WRITEMASK, 1);
    glClearStencil(0x1234); pi("ClearStencil(0x1234)", GL_STENCIL_CLEAR_VALUE, 1);
    glIndexMask(0xFFFFFFFF); pi("IndexMask(~0)", GL_INDEX_WRITEMASK, 1);
    float cols[][4] = {{0.5f, 1, 0, -1}, {0.25f, 0.75f, 1.5f, -0.5f}, {1e-9f, 0.999999f, 0.1f, 0.3f}, {2, -2, 0.0000001f, 0.4999999f}};
    for (int k = 0; k < 4; k++) {
        glColor4fv(cols[k]); pi("CURRENT_COLOR", GL_CURRENT_COLOR, 4);
        glClearColor(cols[k][0], cols[k][1], cols[k][2], cols[k][3]); pi("COLOR_CLEAR_VALUE", GL_COLOR_CLEAR_VALUE, 4);
        GLfloat a[4] = {cols[k][0], cols[k][1], cols[k][2], cols[k][3]};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, a); pi("LIGHT_MODEL_AMBIENT", GL_LIGHT_MODEL_AMBIENT, 4);
        glNormal3f(cols[k][0], cols[k][1], cols[k][2]); pi("CURRENT_NORMAL", GL_CURRENT_NORMAL, 3);
        glTexCoord4fv(cols[k]); pi("CURRENT_TEXTURE_COORDS", GL_CURRENT_TEXTURE_COORDS, 4);
        glSecondaryColor3fv(cols[k]); pi("CURRENT_SECONDARY_COLOR", GL_CURRENT_SECONDARY_COLOR, 4);
        glFogfv(GL_FOG_COLOR, cols[k]); pi("FOG_COLOR", GL_FOG_COLOR, 4);
        glBlendColor(cols[k][0], cols[k][1], cols[k][2], cols[k][3]); pi("BLEND_COLOR", GL_BLEND_COLOR, 4);
        glDepthRange(cols[k][0], cols[k][1]); pi("DEPTH_RANGE", GL_DEPTH_RANGE, 2);
        glClearDepth(cols[k][1]); pi("DEPTH_CLEAR_VALUE", GL_DEPTH_CLEAR_VALUE, 1);
        glAlphaFunc(GL_LESS, cols[k][0]); pi("ALPHA_TEST_REF", GL_ALPHA_TEST_REF, 1);
        glClearAccum(cols[k][0], cols[k][1], cols[k][2], cols[k][3]); pi("ACCUM_CLEAR_VALUE", GL_ACCUM_CLEAR_VALUE, 4);
        glPointSize(cols[k][1] * 3 + 0.7f); pi("POINT_SIZE", GL_POINT_SIZE, 1);
        glLineWidth(cols[k][1] * 3 + 1.5f); pi("LINE_WIDTH", GL_LINE_WIDTH, 1);
        glFogf(GL_FOG_DENSITY, cols[k][1] + 2.5f); pi("FOG_DENSITY", GL_FOG_DENSITY, 1);
        glFogf(GL_FOG_START, cols[k][0] * 7 - 0.5f); pi("FOG_START", GL_FOG_START, 1);
    }
    glMatrixMode(GL_MODELVIEW);
    GLfloat m[16] = {0.5f, -0.5f, 1.5f, -1.5f, 2.5f, -2.5f, 0.4999f, 1e9f, -1e9f, 3e9f, 0.25f, 0.75f, 1, 0, 0, 1};
    glLoadMatrixf(m); pi("MODELVIEW_MATRIX", GL_MODELVIEW_MATRIX, 16);
    glViewport(0, 0, 8, 8); glScissor(1, 2, 3, 4); pi("SCISSOR_BOX", GL_SCISSOR_BOX, 4);
    glRasterPos2f(1.5f, 2.5f); pi("CURRENT_RASTER_POSITION", GL_CURRENT_RASTER_POSITION, 4);
    pi("CURRENT_RASTER_COLOR", GL_CURRENT_RASTER_COLOR, 4);
    err("end");
    return 0;
}
