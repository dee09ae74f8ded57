/* Minimized by fuzz/run.py from seed 5016 (400 calls), call 54: glColorPointer err 0x500 0x501
 * (entry point, kind, Mesa, fixedgl). Build: cc -I fuzz glColorPointer_err_500_501.c -lOSMesa -lm;
 * run on Mesa and with LD_LIBRARY_PATH=target/dropin; each line prints the error after a call. */
#include "harness.h"
static void E(const char *i) { printf("%s 0x%x\n", i, glGetError()); }
int main(void)
{
    fz_out = stdout;
    fz_setup();
    glColorPointer(1, 0x1, 4, (IN + 116)); E("54"); /* Mesa: error 0x500 ret -; fixedgl: error 0x501 ret - */
    return 0;
}
