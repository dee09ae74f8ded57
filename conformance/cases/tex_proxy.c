/* clause: GL 1.5 §3.8.1 proxy textures (GL_PROXY_TEXTURE_1D/2D/3D/CUBE_MAP): a supported image sets the proxy's level parameters, an oversized one zeroes them without an error; glTexSubImage/glBindTexture on proxies are errors */
#include "tex.h"
int main(int argc, char **argv) {
    case_begin(argc, argv, 8, 8);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 256, 128, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL); tx_err("proxy 256x128");
    tx_print_level(GL_PROXY_TEXTURE_2D, 0);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 65536, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL); tx_err("proxy 65536x4");
    tx_print_level(GL_PROXY_TEXTURE_2D, 0);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 16384, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL); tx_err("proxy 16384^2");
    tx_print_level(GL_PROXY_TEXTURE_2D, 0);
    glTexImage1D(GL_PROXY_TEXTURE_1D, 0, GL_LUMINANCE8, 100, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, NULL); tx_err("proxy 1D 100");
    tx_print_level(GL_PROXY_TEXTURE_1D, 0);
    glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGB8, 64, 32, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, NULL); tx_err("proxy 3D");
    tx_print_level(GL_PROXY_TEXTURE_3D, 0);
    glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGB8, 4096, 32, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, NULL); tx_err("proxy 3D 4096");
    tx_print_level(GL_PROXY_TEXTURE_3D, 0);
    glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA8, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL); tx_err("proxy cube 32");
    tx_print_level(GL_PROXY_TEXTURE_CUBE_MAP, 0);
    glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA8, 32, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL); tx_err("proxy cube 32x16");
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 64, 64, 0, GL_DEPTH_COMPONENT, GL_FLOAT, NULL); tx_err("proxy depth");
    tx_print_level(GL_PROXY_TEXTURE_2D, 0);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 3, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL); tx_err("proxy level 3");
    tx_print_level(GL_PROXY_TEXTURE_2D, 3);
    glTexSubImage2D(GL_PROXY_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, "abcd"); tx_err("TexSubImage2D on proxy");
    glBindTexture(GL_PROXY_TEXTURE_2D, 1); tx_err("BindTexture proxy");
    glCopyTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 0, 0, 4, 4, 0); tx_err("CopyTexImage2D proxy");
    return case_finish();
}
