/* Minimized by fuzz/run.py from seed 5053 (400 calls), call 93: glDisable err 0x0 0x500
 * (entry point, kind, Mesa, fixedgl). Build: cc -I fuzz glDisable_err_0_500.c -lOSMesa -lm;
 * run on Mesa and with LD_LIBRARY_PATH=target/dropin; each line prints the error after a call. */
#include "harness.h"
static void E(const char *i) { printf("%s 0x%x\n", i, glGetError()); }
int main(void)
{
    fz_out = stdout;
    fz_setup();
    glDisable(0x8079); E("93"); /* Mesa: error 0x0 ret -; fixedgl: error 0x500 ret - */
    return 0;
}
