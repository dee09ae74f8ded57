/* probe_choose.c - the storage st_choose_format picks on llvmpipe for every GL 1.5 internal format with
 * every upload format/type: component sizes reported by glGetTexLevelParameter after glTexImage2D
 * (a 2x2 image), or the GL error. Lines: internal format type | R G B A L I D | error.
 * build: cc -O1 -o probe_choose probe_choose.c -lOSMesa -lGL
 * run:   ./probe_choose > probe_choose.out */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>
int main(void)
{
    static const GLenum ifmts[] = {
        GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA, 1, 2, 3, 4, GL_DEPTH_COMPONENT,
        GL_ALPHA4, GL_ALPHA8, GL_ALPHA12, GL_ALPHA16, GL_LUMINANCE4, GL_LUMINANCE8, GL_LUMINANCE12, GL_LUMINANCE16,
        GL_LUMINANCE4_ALPHA4, GL_LUMINANCE6_ALPHA2, GL_LUMINANCE8_ALPHA8, GL_LUMINANCE12_ALPHA4, GL_LUMINANCE12_ALPHA12,
        GL_LUMINANCE16_ALPHA16, GL_INTENSITY4, GL_INTENSITY8, GL_INTENSITY12, GL_INTENSITY16, GL_R3_G3_B2, GL_RGB4,
        GL_RGB5, GL_RGB8, GL_RGB10, GL_RGB12, GL_RGB16, GL_RGBA2, GL_RGBA4, GL_RGB5_A1, GL_RGBA8, GL_RGB10_A2,
        GL_RGBA12, GL_RGBA16, GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32,
    };
    static const GLenum fmts[] = { GL_RGBA, GL_BGRA, GL_RGB, GL_BGR, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA,
                                   GL_RED, GL_GREEN, GL_BLUE, GL_DEPTH_COMPONENT };
    static const GLenum types[] = { GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT,
                                    GL_FLOAT, GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE_2_3_3_REV, GL_UNSIGNED_SHORT_5_6_5,
                                    GL_UNSIGNED_SHORT_5_6_5_REV, GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_SHORT_4_4_4_4_REV,
                                    GL_UNSIGNED_SHORT_5_5_5_1, GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_UNSIGNED_INT_8_8_8_8,
                                    GL_UNSIGNED_INT_8_8_8_8_REV, GL_UNSIGNED_INT_10_10_10_2, GL_UNSIGNED_INT_2_10_10_10_REV };
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    void *b = calloc(16 * 16, 4);
    OSMesaMakeCurrent(c, b, GL_UNSIGNED_BYTE, 16, 16);
    static unsigned char data[4 * 4 * 16];
    printf("# internal format type | R G B A L I D | GL error (0 = none)\n");
    for (size_t i = 0; i < sizeof ifmts / sizeof ifmts[0]; i++)
        for (size_t f = 0; f < sizeof fmts / sizeof fmts[0]; f++)
            for (size_t t = 0; t < sizeof types / sizeof types[0]; t++) {
                while (glGetError()) ;
                glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, data); /* reset */
                glTexImage2D(GL_TEXTURE_2D, 0, ifmts[i], 2, 2, 0, fmts[f], types[t], data);
                GLenum e = glGetError();
                GLint s[7] = { 0 };
                GLenum q[7] = { GL_TEXTURE_RED_SIZE, GL_TEXTURE_GREEN_SIZE, GL_TEXTURE_BLUE_SIZE, GL_TEXTURE_ALPHA_SIZE,
                                GL_TEXTURE_LUMINANCE_SIZE, GL_TEXTURE_INTENSITY_SIZE, GL_TEXTURE_DEPTH_SIZE };
                if (!e)
                    for (int k = 0; k < 7; k++) glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, q[k], &s[k]);
                printf("0x%04x 0x%04x 0x%04x | %d %d %d %d %d %d %d | 0x%04x\n", ifmts[i], fmts[f], types[t], s[0], s[1], s[2],
                       s[3], s[4], s[5], s[6], e);
            }
    return 0;
}
