/* Walks GL_EXTENSIONS (issue 23 §13): every listed extension must be one this table knows, and
 * each of its entry points must resolve through OSMesaGetProcAddress and as an exported
 * symbol. `extensions list` prints the string one name a line instead. */
#define _GNU_SOURCE
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <dlfcn.h>
#include <stdio.h>
#include <string.h>
static const char *const table[][40] = {
    {"GL_WIN_phong_shading"}, {"GL_EXT_separate_specular_color"}, {"GL_EXT_rescale_normal"},
    {"GL_EXT_abgr"}, {"GL_EXT_bgra"}, {"GL_EXT_packed_pixels"}, {"GL_EXT_stencil_wrap"},
    {"GL_EXT_secondary_color", "glSecondaryColor3bEXT", "glSecondaryColor3bvEXT", "glSecondaryColor3dEXT",
     "glSecondaryColor3dvEXT", "glSecondaryColor3fEXT", "glSecondaryColor3fvEXT", "glSecondaryColor3iEXT",
     "glSecondaryColor3ivEXT", "glSecondaryColor3sEXT", "glSecondaryColor3svEXT", "glSecondaryColor3ubEXT",
     "glSecondaryColor3ubvEXT", "glSecondaryColor3uiEXT", "glSecondaryColor3uivEXT", "glSecondaryColor3usEXT",
     "glSecondaryColor3usvEXT", "glSecondaryColorPointerEXT"},
    {"GL_ARB_transpose_matrix", "glLoadTransposeMatrixfARB", "glLoadTransposeMatrixdARB",
     "glMultTransposeMatrixfARB", "glMultTransposeMatrixdARB"},
    {"GL_ARB_window_pos", "glWindowPos2dARB", "glWindowPos2dvARB", "glWindowPos2fARB", "glWindowPos2fvARB",
     "glWindowPos2iARB", "glWindowPos2ivARB", "glWindowPos2sARB", "glWindowPos2svARB", "glWindowPos3dARB",
     "glWindowPos3dvARB", "glWindowPos3fARB", "glWindowPos3fvARB", "glWindowPos3iARB", "glWindowPos3ivARB",
     "glWindowPos3sARB", "glWindowPos3svARB"},
    {"GL_EXT_multi_draw_arrays", "glMultiDrawArraysEXT", "glMultiDrawElementsEXT"},
    {"GL_EXT_draw_range_elements", "glDrawRangeElementsEXT"},
    {"GL_EXT_provoking_vertex", "glProvokingVertexEXT"},
    {"GL_ARB_provoking_vertex", "glProvokingVertex"},
    {"GL_ARB_vertex_buffer_object", "glBindBufferARB", "glDeleteBuffersARB", "glGenBuffersARB",
     "glIsBufferARB", "glBufferDataARB", "glBufferSubDataARB", "glGetBufferSubDataARB", "glMapBufferARB",
     "glUnmapBufferARB", "glGetBufferParameterivARB", "glGetBufferPointervARB"},
    {"GL_ARB_multitexture", "glActiveTextureARB", "glClientActiveTextureARB", "glMultiTexCoord1dARB", "glMultiTexCoord1dvARB", "glMultiTexCoord1fARB", "glMultiTexCoord1fvARB", "glMultiTexCoord1iARB", "glMultiTexCoord1ivARB", "glMultiTexCoord1sARB", "glMultiTexCoord1svARB", "glMultiTexCoord2dARB", "glMultiTexCoord2dvARB", "glMultiTexCoord2fARB", "glMultiTexCoord2fvARB", "glMultiTexCoord2iARB", "glMultiTexCoord2ivARB", "glMultiTexCoord2sARB", "glMultiTexCoord2svARB", "glMultiTexCoord3dARB", "glMultiTexCoord3dvARB", "glMultiTexCoord3fARB", "glMultiTexCoord3fvARB", "glMultiTexCoord3iARB", "glMultiTexCoord3ivARB", "glMultiTexCoord3sARB", "glMultiTexCoord3svARB", "glMultiTexCoord4dARB", "glMultiTexCoord4dvARB", "glMultiTexCoord4fARB", "glMultiTexCoord4fvARB", "glMultiTexCoord4iARB", "glMultiTexCoord4ivARB", "glMultiTexCoord4sARB", "glMultiTexCoord4svARB"},
    {"GL_EXT_fog_coord", "glFogCoordfEXT", "glFogCoordfvEXT", "glFogCoorddEXT", "glFogCoorddvEXT", "glFogCoordPointerEXT"},
    {"GL_ARB_point_parameters", "glPointParameterfARB", "glPointParameterfvARB"},
    {"GL_EXT_point_parameters", "glPointParameterfEXT", "glPointParameterfvEXT"},
    {"GL_EXT_blend_color", "glBlendColorEXT"},
    {"GL_EXT_blend_minmax", "glBlendEquationEXT"},
    {"GL_EXT_blend_func_separate", "glBlendFuncSeparateEXT"},
    {"GL_ARB_texture_compression", "glCompressedTexImage1DARB", "glCompressedTexImage2DARB", "glCompressedTexImage3DARB", "glCompressedTexSubImage1DARB", "glCompressedTexSubImage2DARB", "glCompressedTexSubImage3DARB", "glGetCompressedTexImageARB"},
    {"GL_EXT_texture3D", "glTexImage3DEXT", "glTexSubImage3DEXT"},
    {"GL_EXT_blend_subtract"},
    {"GL_ARB_texture_cube_map"},
    {"GL_EXT_texture_lod_bias"},
    {"GL_ARB_texture_env_combine"},
    {"GL_ARB_texture_env_dot3"},
    {"GL_ARB_texture_env_crossbar"},
    {"GL_ARB_texture_env_add"},
    {"GL_EXT_texture_env_add"},
    {"GL_EXT_texture_env_combine"},
    {"GL_EXT_texture_env_dot3"},
    {"GL_ARB_depth_texture"},
    {"GL_ARB_shadow"},
    {"GL_ARB_texture_border_clamp"},
    {"GL_ARB_texture_mirrored_repeat"},
    {"GL_SGIS_generate_mipmap"},
    {"GL_SGIS_texture_edge_clamp"},
    {"GL_EXT_texture_edge_clamp"},
    {"GL_SGIS_texture_lod"},
    {"GL_ARB_texture_non_power_of_two"},
    {"GL_EXT_texture_compression_s3tc"},
    {"GL_ARB_occlusion_query", "glGenQueriesARB", "glDeleteQueriesARB", "glIsQueryARB", "glBeginQueryARB",
     "glEndQueryARB", "glGetQueryivARB", "glGetQueryObjectivARB", "glGetQueryObjectuivARB"},
};
int main(int argc, char **argv) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    static unsigned char buf[16 * 16 * 4];
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 16, 16)) return 1;
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    char s[65536];
    snprintf(s, sizeof s, "%s", ext ? ext : "");
    int listed = 0, unknown = 0, unresolved = 0, resolved = 0;
    for (char *e = strtok(s, " "); e; e = strtok(NULL, " ")) {
        listed++;
        if (argc > 1 && !strcmp(argv[1], "list")) { printf("%s\n", e); continue; }
        int k = -1;
        for (unsigned i = 0; i < sizeof table / sizeof table[0]; i++) if (!strcmp(table[i][0], e)) k = (int)i;
        if (k < 0) { printf("unknown extension %s\n", e); unknown++; continue; }
        for (int j = 1; j < 40 && table[k][j]; j++) {
            int p = OSMesaGetProcAddress(table[k][j]) != NULL, d = dlsym(RTLD_DEFAULT, table[k][j]) != NULL;
            if (p && d) resolved++;
            else { printf("%s: %s unresolved (proc address %d, symbol %d)\n", e, table[k][j], p, d); unresolved++; }
        }
    }
    if (argc == 1) printf("%d listed, %d unknown, %d entry points resolved, %d unresolved\n", listed, unknown, resolved, unresolved);
    OSMesaDestroyContext(ctx);
    return 0;
}
