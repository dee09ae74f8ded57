/* Minimized by fuzz/run.py from seed 5002 (400 calls), call 69: glArrayElement err 0x0 0x501
 * (entry point, kind, Mesa, fixedgl). Build: cc -I fuzz glArrayElement_err_0_501.c -lOSMesa -lm;
 * run on Mesa and with LD_LIBRARY_PATH=target/dropin; each line prints the error after a call. */
#include "harness.h"
static void E(const char *i) { printf("%s 0x%x\n", i, glGetError()); }
int main(void)
{
    fz_out = stdout;
    fz_setup();
    glArrayElement(-88); E("69"); /* Mesa: error 0x0 ret -; fixedgl: error 0x501 ret - */
    return 0;
}
