/* Minimized by fuzz/run.py from seed 5001 (400 calls), call 34: glGetTexLevelParameterfv out  
 * (entry point, kind, Mesa, fixedgl). Build: cc -I fuzz glGetTexLevelParameterfv_out__.c -lOSMesa -lm;
 * run on Mesa and with LD_LIBRARY_PATH=target/dropin; each line prints the error after a call. */
#include "harness.h"
static void E(const char *i) { printf("%s 0x%x\n", i, glGetError()); }
int main(void)
{
    fz_out = stdout;
    fz_setup();
    glGetTexLevelParameterfv(0x8064, 5, 0x37524b57, (GLfloat *)OUT); E("34"); /* Mesa: error 0x500 ret -; fixedgl: error 0x500 ret - */
    return 0;
}
