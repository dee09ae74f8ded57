/* Minimized by fuzz/run.py from seed 5046 (400 calls), call 78: glEnd err 0x502 0x501
 * (entry point, kind, Mesa, fixedgl). Build: cc -I fuzz glEnd_err_502_501.c -lOSMesa -lm;
 * run on Mesa and with LD_LIBRARY_PATH=target/dropin; each line prints the error after a call. */
#include "harness.h"
static void E(const char *i) { printf("%s 0x%x\n", i, glGetError()); }
int main(void)
{
    fz_out = stdout;
    fz_setup();
    glBegin(0x7); E("57"); /* Mesa: error 0x0 ret -; fixedgl: error 0x0 ret - */
    glDrawRangeElements(0x2, 8u, 2u, 7, 0x8368, (ZERO + 2)); E("74"); /* Mesa: error 0x0 ret -; fixedgl: error 0x0 ret - */
    glEnd(); E("78"); /* Mesa: error 0x502 ret -; fixedgl: error 0x501 ret - */
    return 0;
}
