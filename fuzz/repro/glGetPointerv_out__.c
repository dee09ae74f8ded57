/* Minimized by fuzz/run.py from seed 5017 (400 calls), call 4: glGetPointerv out  
 * (entry point, kind, Mesa, fixedgl). Build: cc -I fuzz glGetPointerv_out__.c -lOSMesa -lm;
 * run on Mesa and with LD_LIBRARY_PATH=target/dropin; each line prints the error after a call. */
#include "harness.h"
static void E(const char *i) { printf("%s 0x%x\n", i, glGetError()); }
int main(void)
{
    fz_out = stdout;
    fz_setup();
    glGetPointerv(0x8071, (void **)OUT); E("4"); /* Mesa: error 0x500 ret -; fixedgl: error 0x500 ret - */
    return 0;
}
