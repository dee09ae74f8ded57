/* clause: GL 2.1 §6.2 state tables: initial values of viewport, depth range, current colour/normal, limits (GL_MAX_LIGHTS = 8), shade model, face state; mesa-behaviour.md §2 defaults */
#include "case.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 40, 30);
    GLint iv[4];
    GLfloat fv[4];
    glGetIntegerv(GL_VIEWPORT, iv); case_print4i("GL_VIEWPORT", iv);
    glGetFloatv(GL_DEPTH_RANGE, fv); printf("GL_DEPTH_RANGE: %g %g\n", fv[0], fv[1]);
    glGetFloatv(GL_CURRENT_COLOR, fv); case_print4f("GL_CURRENT_COLOR", fv);
    glGetFloatv(GL_CURRENT_NORMAL, fv); printf("GL_CURRENT_NORMAL: %g %g %g\n", fv[0], fv[1], fv[2]);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, fv); case_print4f("GL_COLOR_CLEAR_VALUE", fv);
    glGetFloatv(GL_DEPTH_CLEAR_VALUE, fv); printf("GL_DEPTH_CLEAR_VALUE: %g\n", fv[0]);
    static const struct { GLenum e; const char *n; } ints[] = {
        {GL_MAX_LIGHTS, "GL_MAX_LIGHTS"}, {GL_MAX_CLIP_PLANES, "GL_MAX_CLIP_PLANES"},
        {GL_MAX_MODELVIEW_STACK_DEPTH, "GL_MAX_MODELVIEW_STACK_DEPTH"}, {GL_MAX_PROJECTION_STACK_DEPTH, "GL_MAX_PROJECTION_STACK_DEPTH"},
        {GL_SHADE_MODEL, "GL_SHADE_MODEL"}, {GL_FRONT_FACE, "GL_FRONT_FACE"}, {GL_CULL_FACE_MODE, "GL_CULL_FACE_MODE"},
        {GL_DEPTH_FUNC, "GL_DEPTH_FUNC"}, {GL_MATRIX_MODE, "GL_MATRIX_MODE"}, {GL_MODELVIEW_STACK_DEPTH, "GL_MODELVIEW_STACK_DEPTH"},
        {GL_RED_BITS, "GL_RED_BITS"}, {GL_GREEN_BITS, "GL_GREEN_BITS"}, {GL_BLUE_BITS, "GL_BLUE_BITS"}, {GL_ALPHA_BITS, "GL_ALPHA_BITS"},
        {GL_DEPTH_BITS, "GL_DEPTH_BITS"}, {GL_STENCIL_BITS, "GL_STENCIL_BITS"}, {GL_SUBPIXEL_BITS, "GL_SUBPIXEL_BITS"},
        {GL_POLYGON_MODE, "GL_POLYGON_MODE"}, {GL_BLEND_SRC, "GL_BLEND_SRC"}, {GL_BLEND_DST, "GL_BLEND_DST"},
    };
    for (unsigned i = 0; i < sizeof ints / sizeof ints[0]; i++) {
        GLint v[2] = {-7, -7};
        glGetIntegerv(ints[i].e, v);
        printf("%s: %d\n", ints[i].n, v[0]);
    }
    static const struct { GLenum e; const char *n; } caps[] = {
        {GL_DEPTH_TEST, "GL_DEPTH_TEST"}, {GL_CULL_FACE, "GL_CULL_FACE"}, {GL_LIGHTING, "GL_LIGHTING"}, {GL_LIGHT0, "GL_LIGHT0"},
        {GL_NORMALIZE, "GL_NORMALIZE"}, {GL_RESCALE_NORMAL, "GL_RESCALE_NORMAL"}, {GL_COLOR_MATERIAL, "GL_COLOR_MATERIAL"},
        {GL_SCISSOR_TEST, "GL_SCISSOR_TEST"}, {GL_BLEND, "GL_BLEND"}, {GL_DITHER, "GL_DITHER"}, {GL_POINT_SMOOTH, "GL_POINT_SMOOTH"},
    };
    for (unsigned i = 0; i < sizeof caps / sizeof caps[0]; i++) printf("glIsEnabled(%s): %d\n", caps[i].n, glIsEnabled(caps[i].e));
    GLboolean b[4];
    glGetBooleanv(GL_COLOR_WRITEMASK, b);
    printf("GL_COLOR_WRITEMASK: %d %d %d %d\n", b[0], b[1], b[2], b[3]);
    return case_finish();
}
