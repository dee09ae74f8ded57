/* Feedback helpers for the evaluator cases: runs drawing code in GL_FEEDBACK mode with
 * GL_3D_COLOR and prints every token and vertex (window x y z, colour) exactly. */
#ifndef FIXEDGL_FEEDBACK_DUMP_H
#define FIXEDGL_FEEDBACK_DUMP_H
#include "case.h"
static GLfloat fbd_buf[16384];
static void fbd_begin(void) { glFeedbackBuffer(16384, GL_3D_COLOR, fbd_buf); glRenderMode(GL_FEEDBACK); }
static void fbd_end(const char *tag) {
    int n = glRenderMode(GL_RENDER);
    printf("%s: %d values\n", tag, n);
    for (int i = 0; i < n;) {
        int tok = (int)fbd_buf[i++];
        int nv = tok == GL_POINT_TOKEN ? 1 : tok == GL_LINE_TOKEN || tok == GL_LINE_RESET_TOKEN ? 2 : tok == GL_POLYGON_TOKEN ? (int)fbd_buf[i++] : 0;
        printf("  0x%x:", tok);
        for (int v = 0; v < nv; v++) {
            printf(" [");
            for (int k = 0; k < 7; k++) printf("%s%.9g", k ? " " : "", fbd_buf[i++]);
            printf("]");
        }
        printf("\n");
        if (!nv) break;
    }
}
#endif
