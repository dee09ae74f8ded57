/* Minimized by fuzz/run.py from seed 5023 (400 calls), call 187: glGenTextures out  
 * (entry point, kind, Mesa, fixedgl). Build: cc -I fuzz glGenTextures_out__.c -lOSMesa -lm;
 * run on Mesa and with LD_LIBRARY_PATH=target/dropin; each line prints the error after a call. */
#include "harness.h"
static void E(const char *i) { printf("%s 0x%x\n", i, glGetError()); }
int main(void)
{
    fz_out = stdout;
    fz_setup();
    glBegin(0x0); E("177"); /* Mesa: error 0x0 ret -; fixedgl: error 0x0 ret - */
    glGenTextures(61, (GLuint *)OUT); E("187"); /* Mesa: error 0x0 ret -; fixedgl: error 0x0 ret - */
    return 0;
}
