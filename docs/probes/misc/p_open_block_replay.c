/* A GL_COMPILE list ending inside its glBegin/glEnd block, replayed and completed by an immediate vertex, in feedback: Mesa replays a list holding glVertex3f positions wrong (list 3: (0,0), (0,0), (2,16) instead of (2,16), (8,16), (2,28)). */
#include "pr.h"
int main(void) {
    ctx_open(32, 32); ortho();
    GLfloat fb[64];
    glNewList(2, GL_COMPILE); glBegin(GL_TRIANGLES); glVertex2f(2, 16); glVertex2f(8, 16); glEndList();
    glFeedbackBuffer(64, GL_4D_COLOR_TEXTURE, fb); glRenderMode(GL_FEEDBACK);
    glCallList(2); glVertex2f(2, 28); glEnd();
    int n = glRenderMode(GL_RENDER);
    printf("n=%d:", n); for (int i = 0; i < n; i++) printf(" %g", fb[i]); printf("\n");
    glFeedbackBuffer(64, GL_4D_COLOR_TEXTURE, fb); glRenderMode(GL_FEEDBACK);
    glCallList(2); glVertex3f(2, 28, 0); glEnd();
    n = glRenderMode(GL_RENDER);
    printf("n=%d:", n); for (int i = 0; i < n; i++) printf(" %g", fb[i]); printf("\n");
    glFeedbackBuffer(64, GL_4D_COLOR_TEXTURE, fb); glRenderMode(GL_FEEDBACK);
    glCallList(2); glVertex4f(2, 28, 0, 1); glEnd();
    n = glRenderMode(GL_RENDER);
    printf("n=%d:", n); for (int i = 0; i < n; i++) printf(" %g", fb[i]); printf("\n");
    glNewList(3, GL_COMPILE); glBegin(GL_TRIANGLES); glVertex3f(2, 16, 0); glVertex3f(8, 16, 0); glEndList();
    glFeedbackBuffer(64, GL_4D_COLOR_TEXTURE, fb); glRenderMode(GL_FEEDBACK);
    glCallList(3); glVertex3f(2, 28, 0); glEnd();
    n = glRenderMode(GL_RENDER);
    printf("list3 n=%d:", n); for (int i = 0; i < n; i++) printf(" %g", fb[i]); printf("\n");
    return 0;
}
