/* Minimized by fuzz/run.py from seed 5043 (400 calls), call 68: glGetCompressedTexImage err 0x501 0x502
 * (entry point, kind, Mesa, fixedgl). Build: cc -I fuzz glGetCompressedTexImage_err_501_502.c -lOSMesa -lm;
 * run on Mesa and with LD_LIBRARY_PATH=target/dropin; each line prints the error after a call. */
#include "harness.h"
static void E(const char *i) { printf("%s 0x%x\n", i, glGetError()); }
int main(void)
{
    fz_out = stdout;
    fz_setup();
    glGetCompressedTexImage(0xde1, 7, (void *)OUT); E("68"); /* Mesa: error 0x501 ret -; fixedgl: error 0x502 ret - */
    return 0;
}
