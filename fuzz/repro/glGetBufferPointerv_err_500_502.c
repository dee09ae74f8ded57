/* Minimized by fuzz/run.py from seed 5014 (400 calls), call 25: glGetBufferPointerv err 0x500 0x502
 * (entry point, kind, Mesa, fixedgl). Build: cc -I fuzz glGetBufferPointerv_err_500_502.c -lOSMesa -lm;
 * run on Mesa and with LD_LIBRARY_PATH=target/dropin; each line prints the error after a call. */
#include "harness.h"
static void E(const char *i) { printf("%s 0x%x\n", i, glGetError()); }
int main(void)
{
    fz_out = stdout;
    fz_setup();
    glGetBufferPointerv(0x8892, 0x806b, (void **)OUT); E("25"); /* Mesa: error 0x500 ret -; fixedgl: error 0x502 ret - */
    return 0;
}
