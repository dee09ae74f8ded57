/* Texture limits, version and extension facts of Mesa's OSMesa context. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
int main(void) {
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    static unsigned char buf[16 * 16 * 4];
    OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 16, 16);
    printf("version %s\n", glGetString(GL_VERSION));
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    const char *want[] = {"GL_EXT_texture_compression_s3tc", "GL_ARB_texture_compression", "GL_3DFX_texture_compression_FXT1",
                          "GL_EXT_texture_compression_dxt1", "GL_ANGLE_texture_compression_dxt3", "GL_S3_s3tc", "GL_ARB_texture_rectangle",
                          "GL_EXT_texture_array", "GL_ARB_texture_float", "GL_EXT_texture_sRGB", "GL_ARB_texture_rg",
                          "GL_EXT_texture_lod_bias", "GL_ARB_shadow", "GL_ARB_depth_texture", "GL_EXT_texture_filter_anisotropic",
                          "GL_ARB_texture_cube_map_array", "GL_EXT_texture_integer", "GL_ARB_texture_compression_rgtc", "GL_ARB_texture_border_clamp",
                          "GL_EXT_paletted_texture", "GL_EXT_texture_env_dot3", "GL_ARB_texture_env_crossbar", "GL_NV_texture_env_combine4",
                          "GL_ATI_texture_env_combine3", "GL_SGIS_generate_mipmap", "GL_ARB_texture_mirrored_repeat", "GL_ATI_texture_mirror_once",
                          "GL_EXT_texture_mirror_clamp", "GL_ARB_seamless_cube_map", "GL_ARB_texture_swizzle", "GL_EXT_texture_shared_exponent",
                          "GL_ARB_texture_storage", "GL_ARB_shadow_ambient", "GL_ARB_fragment_program", "GL_NV_texture_rectangle", 0};
    for (int i = 0; want[i]; i++) {
        const char *p = strstr(ext, want[i]);
        int found = p && (p[strlen(want[i])] == ' ' || p[strlen(want[i])] == 0);
        printf("%s %s\n", want[i], found ? "yes" : "no");
    }
    struct { const char *n; GLenum e; int cnt; } q[] = {
        {"MAX_TEXTURE_SIZE", GL_MAX_TEXTURE_SIZE, 1}, {"MAX_3D_TEXTURE_SIZE", GL_MAX_3D_TEXTURE_SIZE, 1},
        {"MAX_CUBE_MAP_TEXTURE_SIZE", GL_MAX_CUBE_MAP_TEXTURE_SIZE, 1}, {"MAX_TEXTURE_UNITS", GL_MAX_TEXTURE_UNITS, 1},
        {"MAX_TEXTURE_COORDS", GL_MAX_TEXTURE_COORDS, 1}, {"MAX_TEXTURE_IMAGE_UNITS", GL_MAX_TEXTURE_IMAGE_UNITS, 1},
        {"MAX_COMBINED_TEXTURE_IMAGE_UNITS", GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, 1},
        {"MAX_TEXTURE_LOD_BIAS", GL_MAX_TEXTURE_LOD_BIAS, 1}, {"MAX_TEXTURE_STACK_DEPTH", GL_MAX_TEXTURE_STACK_DEPTH, 1},
        {"MAX_TEXTURE_MAX_ANISOTROPY", 0x84FF, 1}, {"MAX_RECTANGLE_TEXTURE_SIZE", 0x84F8, 1}, {"MAX_ARRAY_TEXTURE_LAYERS", 0x88FF, 1},
        {"NUM_COMPRESSED_TEXTURE_FORMATS", GL_NUM_COMPRESSED_TEXTURE_FORMATS, 1},
        {"TEXTURE_COMPRESSION_HINT", GL_TEXTURE_COMPRESSION_HINT, 1}, {"GENERATE_MIPMAP_HINT", GL_GENERATE_MIPMAP_HINT, 1},
        {"ACTIVE_TEXTURE", GL_ACTIVE_TEXTURE, 1}, {"CLIENT_ACTIVE_TEXTURE", GL_CLIENT_ACTIVE_TEXTURE, 1},
        {"TEXTURE_BINDING_1D", GL_TEXTURE_BINDING_1D, 1}, {"TEXTURE_BINDING_2D", GL_TEXTURE_BINDING_2D, 1},
        {"TEXTURE_BINDING_3D", GL_TEXTURE_BINDING_3D, 1}, {"TEXTURE_BINDING_CUBE_MAP", GL_TEXTURE_BINDING_CUBE_MAP, 1},
        {"TEXTURE_STACK_DEPTH", GL_TEXTURE_STACK_DEPTH, 1},
        {0, 0, 0}};
    for (int i = 0; q[i].n; i++) {
        GLint v[64] = {0}; GLfloat f[4] = {0};
        glGetIntegerv(q[i].e, v); glGetFloatv(q[i].e, f);
        GLenum e = glGetError();
        printf("%s %d (float %.9g) err 0x%x\n", q[i].n, v[0], f[0], e);
    }
    GLint n = 0, fm[64];
    glGetIntegerv(GL_NUM_COMPRESSED_TEXTURE_FORMATS, &n);
    glGetIntegerv(GL_COMPRESSED_TEXTURE_FORMATS, fm);
    printf("compressed formats:");
    for (int i = 0; i < n; i++) printf(" 0x%x", fm[i]);
    printf("\n");
    return 0;
}
