/* Minimized by fuzz/run.py from seed 5004 (400 calls), call 32: glCallList err 0x501 0x0
 * (entry point, kind, Mesa, fixedgl). Build: cc -I fuzz glCallList_err_501_0.c -lOSMesa -lm;
 * run on Mesa and with LD_LIBRARY_PATH=target/dropin; each line prints the error after a call. */
#include "harness.h"
static void E(const char *i) { printf("%s 0x%x\n", i, glGetError()); }
int main(void)
{
    fz_out = stdout;
    fz_setup();
    glCallList(0u); E("32"); /* Mesa: error 0x501 ret -; fixedgl: error 0x0 ret - */
    return 0;
}
