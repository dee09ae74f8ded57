/* What Mesa stores for generic compressed and S3TC internal formats; compressed image sizes. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
static void lvl(const char *what) {
    GLint v[12];
    GLenum p[12] = {GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT, GL_TEXTURE_INTERNAL_FORMAT, GL_TEXTURE_COMPRESSED, GL_TEXTURE_COMPRESSED_IMAGE_SIZE,
                    GL_TEXTURE_RED_SIZE, GL_TEXTURE_GREEN_SIZE, GL_TEXTURE_BLUE_SIZE, GL_TEXTURE_ALPHA_SIZE, GL_TEXTURE_LUMINANCE_SIZE, GL_TEXTURE_INTENSITY_SIZE, GL_TEXTURE_DEPTH_SIZE};
    for (int i = 0; i < 12; i++) { v[i] = -1; glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, p[i], &v[i]); }
    GLenum e = glGetError();
    printf("%-28s w %d h %d ifmt 0x%x compressed %d size %d rgba %d %d %d %d l %d i %d d %d err 0x%x\n", what, v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11], e);
}
int main(void) {
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    static unsigned char buf[16 * 16 * 4];
    OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 16, 16);
    unsigned char img[16 * 16 * 4];
    for (int i = 0; i < 16 * 16 * 4; i++) img[i] = (unsigned char)(i * 37 + (i >> 4) * 11);
    struct { const char *n; GLenum f; } fm[] = {
        {"COMPRESSED_ALPHA", GL_COMPRESSED_ALPHA}, {"COMPRESSED_LUMINANCE", GL_COMPRESSED_LUMINANCE},
        {"COMPRESSED_LUMINANCE_ALPHA", GL_COMPRESSED_LUMINANCE_ALPHA}, {"COMPRESSED_INTENSITY", GL_COMPRESSED_INTENSITY},
        {"COMPRESSED_RGB", GL_COMPRESSED_RGB}, {"COMPRESSED_RGBA", GL_COMPRESSED_RGBA},
        {"RGB_S3TC_DXT1", GL_COMPRESSED_RGB_S3TC_DXT1_EXT}, {"RGBA_S3TC_DXT1", GL_COMPRESSED_RGBA_S3TC_DXT1_EXT},
        {"RGBA_S3TC_DXT3", GL_COMPRESSED_RGBA_S3TC_DXT3_EXT}, {"RGBA_S3TC_DXT5", GL_COMPRESSED_RGBA_S3TC_DXT5_EXT},
        {"RGB_FXT1", GL_COMPRESSED_RGB_FXT1_3DFX}, {"RGBA_FXT1", GL_COMPRESSED_RGBA_FXT1_3DFX},
        {"RGB", GL_RGB}, {"RGBA", GL_RGBA}, {"3", 3}, {"4", 4}, {"1", 1}, {"2", 2},
        {0, 0}};
    for (int i = 0; fm[i].n; i++) {
        glTexImage2D(GL_TEXTURE_2D, 0, fm[i].f, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
        GLenum e = glGetError();
        if (e) printf("%s: teximage err 0x%x\n", fm[i].n, e);
        lvl(fm[i].n);
        GLint comp = 0; glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED, &comp);
        if (comp) {
            GLint sz; glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED_IMAGE_SIZE, &sz);
            unsigned char *d = malloc(sz);
            glGetCompressedTexImage(GL_TEXTURE_2D, 0, d);
            printf("   bytes:"); for (int k = 0; k < sz && k < 16; k++) printf(" %02x", d[k]); printf("\n");
            free(d);
        }
        unsigned char back[16 * 16 * 4];
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
        printf("   back:"); for (int k = 0; k < 16; k++) printf(" %d", back[k]); printf("  err 0x%x\n", glGetError());
    }
    glHint(GL_TEXTURE_COMPRESSION_HINT, GL_NICEST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    lvl("COMPRESSED_RGB nicest");
    glHint(GL_TEXTURE_COMPRESSION_HINT, GL_FASTEST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    lvl("COMPRESSED_RGBA fastest");
    return 0;
}
