/* probe_unsized.c - component sizes llvmpipe reports for unsized internal formats depending on the
 * upload format/type (st_format.c st_choose_format: an unsized internalformat picks the pipe format that
 * exactly matches format/type when the driver supports it).
 * build: gcc -O1 -o probe_unsized probe_unsized.c -lOSMesa -lGL ; run: ./probe_unsized > probe_unsized.out */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>
struct c { GLenum ifmt, fmt, type; const char *n; };
static const struct c cs[] = {
    { GL_RGB, GL_RGB, GL_UNSIGNED_BYTE, "RGB / RGB UNSIGNED_BYTE" },
    { GL_RGB, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, "RGB / RGB UNSIGNED_SHORT_5_6_5" },
    { GL_RGB, GL_RGB, GL_UNSIGNED_BYTE_3_3_2, "RGB / RGB UNSIGNED_BYTE_3_3_2" },
    { GL_RGB, GL_RGB, GL_UNSIGNED_SHORT, "RGB / RGB UNSIGNED_SHORT" },
    { GL_RGB, GL_RGB, GL_FLOAT, "RGB / RGB FLOAT" },
    { GL_RGBA, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, "RGBA / RGBA UNSIGNED_SHORT_4_4_4_4" },
    { GL_RGBA, GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, "RGBA / RGBA UNSIGNED_SHORT_5_5_5_1" },
    { GL_RGBA, GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, "RGBA / RGBA UNSIGNED_INT_2_10_10_10_REV" },
    { GL_RGBA, GL_RGBA, GL_UNSIGNED_SHORT, "RGBA / RGBA UNSIGNED_SHORT" },
    { GL_RGBA, GL_RGBA, GL_UNSIGNED_INT, "RGBA / RGBA UNSIGNED_INT" },
    { GL_RGBA, GL_RGBA, GL_FLOAT, "RGBA / RGBA FLOAT" },
    { GL_RGBA, GL_BGRA, GL_UNSIGNED_BYTE, "RGBA / BGRA UNSIGNED_BYTE" },
    { GL_LUMINANCE, GL_LUMINANCE, GL_UNSIGNED_SHORT, "LUMINANCE / LUMINANCE UNSIGNED_SHORT" },
    { GL_ALPHA, GL_ALPHA, GL_UNSIGNED_SHORT, "ALPHA / ALPHA UNSIGNED_SHORT" },
    { GL_LUMINANCE_ALPHA, GL_LUMINANCE_ALPHA, GL_UNSIGNED_SHORT, "LUMINANCE_ALPHA / LUMINANCE_ALPHA UNSIGNED_SHORT" },
    { GL_INTENSITY, GL_LUMINANCE, GL_UNSIGNED_SHORT, "INTENSITY / LUMINANCE UNSIGNED_SHORT" },
    { GL_RGBA8, GL_RGBA, GL_UNSIGNED_SHORT, "RGBA8 / RGBA UNSIGNED_SHORT" },
    { GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, "DEPTH_COMPONENT / DEPTH_COMPONENT UNSIGNED_SHORT" },
    { GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, "DEPTH_COMPONENT / DEPTH_COMPONENT UNSIGNED_INT" },
    { GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT, GL_FLOAT, "DEPTH_COMPONENT / DEPTH_COMPONENT FLOAT" },
    { GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT, GL_FLOAT, "DEPTH_COMPONENT16" },
    { GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_FLOAT, "DEPTH_COMPONENT24" },
    { GL_DEPTH_COMPONENT32, GL_DEPTH_COMPONENT, GL_FLOAT, "DEPTH_COMPONENT32" },
};
int main(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    void *b = calloc(16 * 16, 4);
    OSMesaMakeCurrent(c, b, GL_UNSIGNED_BYTE, 16, 16);
    static unsigned char data[4 * 4 * 16];
    printf("%-50s  R G B A L I D  internal\n", "internalformat / format type");
    for (size_t i = 0; i < sizeof cs / sizeof cs[0]; i++) {
        while (glGetError()) ;
        glTexImage2D(GL_TEXTURE_2D, 0, cs[i].ifmt, 4, 4, 0, cs[i].fmt, cs[i].type, data);
        GLenum e = glGetError();
        GLint s[7], f;
        GLenum q[7] = { GL_TEXTURE_RED_SIZE, GL_TEXTURE_GREEN_SIZE, GL_TEXTURE_BLUE_SIZE, GL_TEXTURE_ALPHA_SIZE,
                        GL_TEXTURE_LUMINANCE_SIZE, GL_TEXTURE_INTENSITY_SIZE, GL_TEXTURE_DEPTH_SIZE };
        for (int k = 0; k < 7; k++) glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, q[k], &s[k]);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &f);
        printf("%-50s  %d %d %d %d %d %d %d  0x%04x%s\n", cs[i].n, s[0], s[1], s[2], s[3], s[4], s[5], s[6], f,
               e ? " (GL error)" : "");
    }
    return 0;
}
