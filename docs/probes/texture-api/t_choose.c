/* Storage chosen for generic compressed formats per target, proxy size limits, depth cube maps. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
static void lv(const char *w, GLenum t) {
    GLint wd = -1, h = -1, d = -1, f = -1, c = -1, b = -1;
    glGetTexLevelParameteriv(t, 0, GL_TEXTURE_WIDTH, &wd);
    glGetTexLevelParameteriv(t, 0, GL_TEXTURE_HEIGHT, &h);
    glGetTexLevelParameteriv(t, 0, GL_TEXTURE_DEPTH, &d);
    glGetTexLevelParameteriv(t, 0, GL_TEXTURE_INTERNAL_FORMAT, &f);
    glGetTexLevelParameteriv(t, 0, GL_TEXTURE_COMPRESSED, &c);
    glGetTexLevelParameteriv(t, 0, GL_TEXTURE_BORDER, &b);
    printf("%-34s w %d h %d d %d ifmt 0x%x compressed %d border %d err 0x%x\n", w, wd, h, d, f, c, b, glGetError());
}
int main(void) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    static unsigned char buf[16 * 16 * 4];
    OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 16, 16);
    static unsigned char img[8 * 8 * 8 * 4];
    glTexImage1D(GL_TEXTURE_1D, 0, GL_COMPRESSED_RGB, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img); lv("1D COMPRESSED_RGB", GL_TEXTURE_1D);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_COMPRESSED_LUMINANCE, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img); lv("1D COMPRESSED_LUMINANCE", GL_TEXTURE_1D);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img); lv("1D DXT1", GL_TEXTURE_1D);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_COMPRESSED_RGB, 8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img); lv("3D COMPRESSED_RGB", GL_TEXTURE_3D);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_COMPRESSED_RGBA, 8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img); lv("3D COMPRESSED_RGBA", GL_TEXTURE_3D);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_COMPRESSED_LUMINANCE, 8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img); lv("3D COMPRESSED_LUMINANCE", GL_TEXTURE_3D);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img); lv("3D DXT1", GL_TEXTURE_3D);
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_COMPRESSED_RGB, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img); lv("CUBE+X COMPRESSED_RGB", GL_TEXTURE_CUBE_MAP_POSITIVE_X);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB, 8, 8, 1, GL_RGBA, GL_UNSIGNED_BYTE, img); lv("2D COMPRESSED_RGB border 1", GL_TEXTURE_2D);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, 8, 1, GL_RGBA, GL_UNSIGNED_BYTE, img); lv("2D DXT1 border 1", GL_TEXTURE_2D);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB, 6, 6, 1, GL_RGBA, GL_UNSIGNED_BYTE, img); lv("2D COMPRESSED_RGB 6x6 border 1", GL_TEXTURE_2D);
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_DEPTH_COMPONENT, 8, 8, 0, GL_DEPTH_COMPONENT, GL_FLOAT, 0); lv("CUBE+X DEPTH", GL_TEXTURE_CUBE_MAP_POSITIVE_X);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_DEPTH_COMPONENT, 8, 8, 8, 0, GL_DEPTH_COMPONENT, GL_FLOAT, 0); lv("3D DEPTH", GL_TEXTURE_3D);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 66, 34, 1, GL_RGBA, GL_UNSIGNED_BYTE, 0); lv("proxy 2D 66x34 border 1", GL_PROXY_TEXTURE_2D);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 16384, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE, 0); lv("proxy 2D 16384^2 rgba8", GL_PROXY_TEXTURE_2D);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA16, 16384, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE, 0); lv("proxy 2D 16384^2 rgba16", GL_PROXY_TEXTURE_2D);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 16385, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, 0); lv("proxy 2D 16385x1", GL_PROXY_TEXTURE_2D);
    glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA8, 1024, 1024, 512, 0, GL_RGBA, GL_UNSIGNED_BYTE, 0); lv("proxy 3D 1024^2x512", GL_PROXY_TEXTURE_3D);
    glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA8, 1024, 1024, 256, 0, GL_RGBA, GL_UNSIGNED_BYTE, 0); lv("proxy 3D 1024^2x256", GL_PROXY_TEXTURE_3D);
    glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA8, 8192, 8192, 0, GL_RGBA, GL_UNSIGNED_BYTE, 0); lv("proxy cube 8192", GL_PROXY_TEXTURE_CUBE_MAP);
    glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA8, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, 0); lv("proxy cube 8x4", GL_PROXY_TEXTURE_CUBE_MAP);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16384, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE, 0); lv("2D 16384^2 rgba8 (real)", GL_TEXTURE_2D);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16, 16384, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE, 0); lv("2D 16384^2 rgba16 (real)", GL_TEXTURE_2D);
    return 0;
}
