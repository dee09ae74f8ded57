/* run: gcc -O1 -o p_hang_bitmap_type p_hang_bitmap_type.c -lOSMesa -lGL -lm && for m in 0 1 2; do LP_NUM_THREADS=0 timeout 10 ./p_hang_bitmap_type $m > /tmp/h.txt 2>&1; echo "mode $m rc=$? lines=$(wc -l < /tmp/h.txt) first: $(head -c 120 /tmp/h.txt | head -2 | tr '\n' '|')"; done > p_hang_bitmap_type.out
 * type GL_BITMAP: mode 0 = glDrawPixels(GL_STENCIL_INDEX), mode 1 = glDrawPixels(GL_COLOR_INDEX), mode 2 = glReadPixels(GL_STENCIL_INDEX). */
#include "pp.h"
int main(int argc, char **argv) {
    setvbuf(stdout, NULL, _IONBF, 0);
    ctx_open(16, 16); int m = atoi(argv[1]); GLubyte bm[2] = {0xA5, 0x5A};
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1); glWindowPos2i(0, 0);
    printf("start\n");
    if (m < 2) glDrawPixels(8, 2, m ? GL_COLOR_INDEX : GL_STENCIL_INDEX, GL_BITMAP, bm);
    else glReadPixels(0, 0, 8, 1, GL_STENCIL_INDEX, GL_BITMAP, bm);
    printf("returned err=%s\n", en(err()));
    if (m) { for (int x = 0; x < 8; x++) printf("%08x ", rd32(x, 0)); printf("\n"); }
    else { for (int x = 0; x < 8; x++) printf("%d ", rds(x, 0)); printf("\n"); }
    return 0;
}
