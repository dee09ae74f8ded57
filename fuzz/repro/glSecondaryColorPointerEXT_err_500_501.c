/* Minimized by fuzz/run.py from seed 5021 (400 calls), call 255: glSecondaryColorPointerEXT err 0x500 0x501
 * (entry point, kind, Mesa, fixedgl). Build: cc -I fuzz glSecondaryColorPointerEXT_err_500_501.c -lOSMesa -lm;
 * run on Mesa and with LD_LIBRARY_PATH=target/dropin; each line prints the error after a call. */
#include "harness.h"
static void E(const char *i) { printf("%s 0x%x\n", i, glGetError()); }
int main(void)
{
    fz_out = stdout;
    fz_setup();
    glSecondaryColorPointerEXT(46, 0x1800, 5, (IN + 4)); E("255"); /* Mesa: error 0x500 ret -; fixedgl: error 0x501 ret - */
    return 0;
}
