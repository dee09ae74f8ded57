/* run: gcc -O1 -ffp-contract=off -o p_feedback_select p_feedback_select.c -lOSMesa -lGLU -lGL -lm && LP_NUM_THREADS=0 ./p_feedback_select > p_feedback_select.out 2>&1
 * Feedback and selection (GL 2.1 §5.2-5.3) on llvmpipe: tokens and vertex values for every
 * primitive and feedback type, clipping, culling, polygon mode, flat shading, wide lines and
 * points, pixel-rectangle tokens, PassThrough, overflow; hit records (depth values, name stack,
 * overflow, errors), gluPickMatrix picking, display lists. */
#include "pp.h"
static GLfloat fb[4096];
int g_vsize;
static GLuint sb[4096];
static void dumpfb(const char *what, GLint n) {
    printf("%s: %d values\n", what, n);
    int i = 0;
    while (i < n && i < 4096) {
        float t = fb[i];
        printf("  ");
        if (t == GL_POINT_TOKEN) printf("POINT"); else if (t == GL_LINE_TOKEN) printf("LINE"); else if (t == GL_LINE_RESET_TOKEN) printf("LINE_RESET");
        else if (t == GL_POLYGON_TOKEN) printf("POLYGON"); else if (t == GL_BITMAP_TOKEN) printf("BITMAP"); else if (t == GL_DRAW_PIXEL_TOKEN) printf("DRAW_PIXEL");
        else if (t == GL_COPY_PIXEL_TOKEN) printf("COPY_PIXEL"); else if (t == GL_PASS_THROUGH_TOKEN) printf("PASS_THROUGH"); else printf("?%g", t);
        i++;
        int nv = 0;
        if (t == GL_POLYGON_TOKEN) { nv = (int)fb[i]; printf(" n=%d", nv); i++; }
        else if (t == GL_LINE_TOKEN || t == GL_LINE_RESET_TOKEN) nv = 2;
        else if (t == GL_PASS_THROUGH_TOKEN) { printf(" %.9g\n", fb[i]); i++; continue; }
        else nv = 1;
        printf("\n");
        for (int v = 0; v < nv && i < n; v++) {
            printf("    v:");
            for (int k = 0; k < g_vsize && i < n; k++) printf(" %.9g", fb[i++]);
            printf("\n");
        }
    }
}

static void fbmode(GLenum type, int vsize) { g_vsize = vsize; glFeedbackBuffer(4096, type, fb); glRenderMode(GL_FEEDBACK); }
static void dumpsel(const char *what, GLint hits) {
    printf("%s: %d hits\n", what, hits);
    int i = 0;
    for (int h = 0; h < hits && i < 4096; h++) {
        GLuint n = sb[i++]; GLuint z1 = sb[i++], z2 = sb[i++];
        printf("  names %u zmin 0x%08x zmax 0x%08x :", n, z1, z2);
        for (GLuint k = 0; k < n; k++) printf(" %u", sb[i++]);
        printf("\n");
    }
}
int main(void) {
    ctx_open(64, 48);
    ortho_window();
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f); glTexCoord4f(0.1f, 0.2f, 0.3f, 0.4f);
    /* 1. every feedback type with one point */
    GLenum types[] = {GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE}; int vs[] = {2, 3, 7, 11, 12};
    const char *tn[] = {"2D", "3D", "3D_COLOR", "3D_COLOR_TEXTURE", "4D_COLOR_TEXTURE"};
    for (int t = 0; t < 5; t++) {
        fbmode(types[t], vs[t]);
        glBegin(GL_POINTS); glVertex3f(10.25f, 20.5f, 0.5f); glEnd();
        char s[64]; sprintf(s, "1. %s point (10.25,20.5,0.5)", tn[t]); dumpfb(s, glRenderMode(GL_RENDER));
    }
    /* 2. primitives */
    fbmode(GL_3D_COLOR, 7);
    glBegin(GL_LINES); glVertex2f(1, 1); glVertex2f(5, 6); glEnd();
    glBegin(GL_LINE_STRIP); glVertex2f(1, 1); glVertex2f(5, 6); glVertex2f(9, 2); glEnd();
    glBegin(GL_LINE_LOOP); glVertex2f(1, 1); glVertex2f(5, 6); glVertex2f(9, 2); glEnd();
    glBegin(GL_TRIANGLES); glColor3f(1, 0, 0); glVertex2f(1, 1); glColor3f(0, 1, 0); glVertex2f(20, 1); glColor3f(0, 0, 1); glVertex2f(1, 20); glEnd();
    glBegin(GL_QUADS); glVertex2f(30, 30); glVertex2f(40, 30); glVertex2f(40, 40); glVertex2f(30, 40); glEnd();
    glBegin(GL_POLYGON); glVertex2f(10, 10); glVertex2f(20, 10); glVertex2f(25, 15); glVertex2f(20, 20); glVertex2f(10, 20); glEnd();
    glBegin(GL_TRIANGLE_STRIP); glVertex2f(1, 1); glVertex2f(1, 5); glVertex2f(5, 1); glVertex2f(5, 5); glEnd();
    glBegin(GL_TRIANGLE_FAN); glVertex2f(1, 1); glVertex2f(5, 1); glVertex2f(5, 5); glVertex2f(1, 5); glEnd();
    glBegin(GL_QUAD_STRIP); glVertex2f(1, 1); glVertex2f(1, 5); glVertex2f(5, 1); glVertex2f(5, 5); glVertex2f(9, 1); glVertex2f(9, 5); glEnd();
    dumpfb("2. lines, strip, loop, triangle (r,g,b), quad, polygon, tri strip, fan, quad strip (3D_COLOR)", glRenderMode(GL_RENDER));
    /* 3. flat shading, two-sided, culling, polygon mode */
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    fbmode(GL_3D_COLOR, 7);
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES); glColor3f(1, 0, 0); glVertex2f(1, 1); glColor3f(0, 1, 0); glVertex2f(20, 1); glColor3f(0, 0, 1); glVertex2f(1, 20); glEnd();
    glBegin(GL_LINES); glColor3f(1, 0, 0); glVertex2f(1, 1); glColor3f(0, 1, 0); glVertex2f(20, 1); glEnd();
    glShadeModel(GL_SMOOTH);
    glEnable(GL_CULL_FACE); glCullFace(GL_BACK);
    glBegin(GL_TRIANGLES); glVertex2f(1, 1); glVertex2f(1, 20); glVertex2f(20, 1); glEnd(); /* CW: culled */
    glBegin(GL_TRIANGLES); glVertex2f(1, 1); glVertex2f(20, 1); glVertex2f(1, 20); glEnd(); /* CCW: kept */
    glDisable(GL_CULL_FACE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_TRIANGLES); glVertex2f(1, 1); glVertex2f(20, 1); glVertex2f(1, 20); glEnd();
    glBegin(GL_QUADS); glVertex2f(30, 30); glEdgeFlag(GL_FALSE); glVertex2f(40, 30); glEdgeFlag(GL_TRUE); glVertex2f(40, 40); glVertex2f(30, 40); glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glBegin(GL_TRIANGLES); glVertex2f(1, 1); glVertex2f(20, 1); glVertex2f(1, 20); glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    dumpfb("3. flat tri, flat line, cull back (CW dropped), polygon mode LINE tri + quad with edge flag, POINT tri", glRenderMode(GL_RENDER));
    /* 4. clipping, wide lines, big points, w */
    fbmode(GL_4D_COLOR_TEXTURE, 12);
    glBegin(GL_TRIANGLES); glVertex2f(-10, 10); glVertex2f(30, 10); glVertex2f(10, 30); glEnd();
    glBegin(GL_LINES); glVertex2f(-10, 5); glVertex2f(10, 5); glEnd();
    glBegin(GL_POINTS); glVertex2f(-1, 5); glVertex2f(64, 48); glEnd();
    glLineWidth(3); glBegin(GL_LINES); glVertex2f(1, 5); glVertex2f(10, 5); glEnd(); glLineWidth(1);
    glPointSize(4); glBegin(GL_POINTS); glVertex2f(5, 5); glEnd(); glPointSize(1);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-1, 1, -1, 1, 1, 10); glMatrixMode(GL_MODELVIEW);
    glBegin(GL_POINTS); glVertex3f(0.5f, 0.25f, -2); glEnd();
    ortho_window();
    dumpfb("4. clipped triangle and line, points out of/at the edge, wide line, big point, frustum point (4D_COLOR_TEXTURE)", glRenderMode(GL_RENDER));
    /* 5. pixel tokens, pass-through, lighting, stipple */
    fbmode(GL_3D_COLOR_TEXTURE, 11);
    glColor4f(0.2f, 0.4f, 0.6f, 0.8f); glRasterPos3f(3.5f, 4.25f, 0.5f);
    glBitmap(1, 1, 0, 0, 2, 3, (const GLubyte *)"\x80");
    GLubyte px[4] = {1, 2, 3, 4}; glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glCopyPixels(0, 0, 2, 2, GL_COLOR);
    glPassThrough(42.5f);
    glRasterPos2f(-5, -5); glBitmap(1, 1, 0, 0, 2, 3, (const GLubyte *)"\x80"); glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glEnable(GL_LINE_STIPPLE); glLineStipple(1, 0xF0F0);
    glBegin(GL_LINE_STRIP); glVertex2f(1, 1); glVertex2f(5, 6); glVertex2f(9, 2); glEnd();
    glBegin(GL_LINES); glVertex2f(1, 1); glVertex2f(5, 6); glVertex2f(9, 2); glVertex2f(3, 3); glEnd();
    glDisable(GL_LINE_STIPPLE);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glNormal3f(0, 0, 1);
    glBegin(GL_POINTS); glVertex2f(7, 7); glEnd();
    glDisable(GL_LIGHTING);
    { GLfloat fv[4]; glGetFloatv(GL_CURRENT_RASTER_POSITION, fv); printf("   raster pos after bitmap in feedback: %g %g\n", fv[0], fv[1]); }
    dumpfb("5. bitmap, drawpixels, copypixels tokens, passthrough, invalid raster pos, stippled strip and lines, lit point (3D_COLOR_TEXTURE)", glRenderMode(GL_RENDER));
    /* 6. overflow and errors */
    glColor4f(1, 1, 1, 1);
    glFeedbackBuffer(5, GL_3D, fb); glRenderMode(GL_FEEDBACK);
    for (int i = 0; i < 6; i++) fb[i] = -7;
    glBegin(GL_POINTS); glVertex2f(1, 1); glVertex2f(2, 2); glEnd();
    GLint r = glRenderMode(GL_RENDER); printf("6. feedback overflow (size 5, 2 points of 4 values): RenderMode returns %d; buffer %g %g %g %g %g | %g\n", r, fb[0], fb[1], fb[2], fb[3], fb[4], fb[5]);
    err(); glFeedbackBuffer(-1, GL_3D, fb); printf("   FeedbackBuffer(-1): %s; ", en(err()));
    glFeedbackBuffer(10, 0x1234, fb); printf("bad type: %s; ", en(err()));
    glFeedbackBuffer(10, GL_2D, NULL); printf("NULL buffer: %s; ", en(err()));
    glFeedbackBuffer(10, GL_2D, fb); glRenderMode(GL_FEEDBACK); glFeedbackBuffer(10, GL_2D, fb); printf("while in feedback: %s; ", en(err())); glRenderMode(GL_RENDER);
    glRenderMode(0x1234); printf("RenderMode(bogus): %s; ", en(err()));
    glBegin(GL_POINTS); glRenderMode(GL_RENDER); glEnd(); printf("RenderMode in Begin/End: %s\n", en(err()));
    { GLint v; glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE, &v); GLint t; glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, &t); GLint m; glGetIntegerv(GL_RENDER_MODE, &m);
      printf("   FEEDBACK_BUFFER_SIZE %d TYPE 0x%x RENDER_MODE 0x%x\n", v, t, m); }
    /* 7. selection */
    glSelectBuffer(4096, sb);
    { GLint v; glGetIntegerv(GL_SELECTION_BUFFER_SIZE, &v); printf("7. SELECTION_BUFFER_SIZE %d\n", v); }
    glRenderMode(GL_SELECT); glInitNames();
    glPushName(1);
    glBegin(GL_TRIANGLES); glVertex3f(1, 1, 0.5f); glVertex3f(20, 1, -0.25f); glVertex3f(1, 20, 0); glEnd();
    glLoadName(2);
    glBegin(GL_POINTS); glVertex3f(5, 5, 1.0f); glEnd();
    glLoadName(3);
    glBegin(GL_POINTS); glVertex3f(5, 5, -1.0f); glEnd();
    glLoadName(4);
    glBegin(GL_POINTS); glVertex3f(-5, 5, 0); glEnd(); /* clipped: no hit */
    glLoadName(5); glPushName(6);
    glBegin(GL_LINES); glVertex3f(-10, 5, 0.9f); glVertex3f(10, 5, 0.9f); glEnd();
    glPopName();
    glRasterPos3f(3, 3, 0.3f);
    glLoadName(7);
    glRasterPos3f(-3, 3, 0.3f);
    glLoadName(8);
    glRectf(2, 2, 6, 6);
    glLoadName(9);
    glEnable(GL_CULL_FACE);
    glBegin(GL_TRIANGLES); glVertex2f(1, 1); glVertex2f(1, 20); glVertex2f(20, 1); glEnd();
    glDisable(GL_CULL_FACE);
    glLoadName(10); glBitmap(1, 1, 0, 0, 0, 0, (const GLubyte *)"\x80"); glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    GLint nh = glRenderMode(GL_RENDER);
    dumpsel("7. hits: tri z .5/-.25/0 (win .25 .625 .5), point z 1 (win 0), point z -1 (win 1), clipped point, clipped line z .9, rasterpos valid, invalid, rect, culled tri, bitmap/drawpixels", nh);
    { GLint d; glGetIntegerv(GL_NAME_STACK_DEPTH, &d); printf("   NAME_STACK_DEPTH after RenderMode(RENDER): %d\n", d); }
    /* 8. name stack errors and overflow */
    err(); glPushName(1); printf("8. PushName in RENDER mode: %s; ", en(err()));
    glPopName(); printf("PopName in RENDER: %s; ", en(err()));
    glLoadName(1); printf("LoadName in RENDER: %s\n", en(err()));
    glRenderMode(GL_SELECT);
    glLoadName(1); printf("   LoadName with empty stack: %s; ", en(err()));
    glPopName(); printf("PopName empty: %s; ", en(err()));
    for (int i = 0; i < 64; i++) glPushName(i);
    printf("64 pushes: %s; ", en(err()));
    glPushName(99); printf("65th push: %s; ", en(err()));
    { GLint d; glGetIntegerv(GL_NAME_STACK_DEPTH, &d); printf("depth %d; ", d); }
    glSelectBuffer(10, sb); printf("SelectBuffer while selecting: %s\n", en(err()));
    glInitNames();
    glRenderMode(GL_RENDER);
    glSelectBuffer(-1, sb); printf("   SelectBuffer(-1): %s; ", en(err()));
    glSelectBuffer(0, sb); glRenderMode(GL_SELECT); printf("RenderMode(SELECT) with size 0: %s; ", en(err()));
    { GLint m; glGetIntegerv(GL_RENDER_MODE, &m); printf("mode now 0x%x\n", m); }
    glRenderMode(GL_RENDER);
    /* overflow: buffer of 7 words, hits of 4 words each */
    for (int i = 0; i < 16; i++) sb[i] = 0xdeadbeef;
    glSelectBuffer(7, sb); glRenderMode(GL_SELECT); glInitNames(); glPushName(11);
    glBegin(GL_POINTS); glVertex2f(5, 5); glEnd(); glLoadName(12);
    glBegin(GL_POINTS); glVertex2f(6, 6); glEnd(); glLoadName(13);
    r = glRenderMode(GL_RENDER);
    printf("   select overflow (size 7, two 4-word hits): RenderMode returns %d; buffer", r); for (int i = 0; i < 9; i++) printf(" %08x", sb[i]); printf("\n");
    /* 9. gluPickMatrix picking */
    {
        GLint vp[4] = {0, 0, 64, 48};
        glSelectBuffer(4096, sb); glRenderMode(GL_SELECT); glInitNames(); glPushName(0);
        glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPickMatrix(12, 10, 3, 3, vp); gluPerspective(60, 64.0 / 48.0, 1, 100);
        glMatrixMode(GL_MODELVIEW); glLoadIdentity();
        for (int k = 0; k < 4; k++) {
            glLoadName(100 + k);
            glPushMatrix(); glTranslatef(-3.0f + 2.0f * k, -1.0f, -6.0f - k); glBegin(GL_QUADS); glVertex2f(-0.8f, -0.8f); glVertex2f(0.8f, -0.8f); glVertex2f(0.8f, 0.8f); glVertex2f(-0.8f, 0.8f); glEnd(); glPopMatrix();
        }
        nh = glRenderMode(GL_RENDER);
        dumpsel("9. gluPickMatrix(12,10,3,3) over 4 quads", nh);
        glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPickMatrix(45, 28, 5, 5, vp); gluPerspective(60, 64.0 / 48.0, 1, 100); glMatrixMode(GL_MODELVIEW);
        glRenderMode(GL_SELECT); glInitNames(); glPushName(0);
        for (int k = 0; k < 4; k++) {
            glLoadName(100 + k);
            glPushMatrix(); glTranslatef(-3.0f + 2.0f * k, -1.0f, -6.0f - k); glBegin(GL_QUADS); glVertex2f(-0.8f, -0.8f); glVertex2f(0.8f, -0.8f); glVertex2f(0.8f, 0.8f); glVertex2f(-0.8f, 0.8f); glEnd(); glPopMatrix();
        }
        nh = glRenderMode(GL_RENDER);
        dumpsel("   gluPickMatrix(45,28,5,5)", nh);
        ortho_window();
    }
    /* 10. display lists */
    {
        GLuint l = glGenLists(1);
        glNewList(l, GL_COMPILE); glPassThrough(7); glBegin(GL_POINTS); glVertex2f(3, 4); glEnd(); glPushName(5); glEndList();
        fbmode(GL_2D, 2); glCallList(l); dumpfb("10. list with PassThrough and a point, in feedback", glRenderMode(GL_RENDER));
        glSelectBuffer(4096, sb); glRenderMode(GL_SELECT); glInitNames(); glCallList(l); glBegin(GL_POINTS); glVertex2f(3, 4); glEnd();
        nh = glRenderMode(GL_RENDER); dumpsel("   list in select (PushName 5 compiled)", nh);
        glNewList(l, GL_COMPILE); glFeedbackBuffer(10, GL_2D, fb); glRenderMode(GL_FEEDBACK); glEndList();
        { GLint m; glGetIntegerv(GL_RENDER_MODE, &m); printf("   RenderMode/FeedbackBuffer inside GL_COMPILE: mode now 0x%x\n", m); }
        glRenderMode(GL_RENDER);
    }
    /* 11. vertex arrays in feedback */
    {
        GLfloat va[] = {1, 1, 10, 1, 1, 10};
        glEnableClientState(GL_VERTEX_ARRAY); glVertexPointer(2, GL_FLOAT, 0, va);
        fbmode(GL_2D, 2); glDrawArrays(GL_TRIANGLES, 0, 3); GLubyte ix[3] = {2, 1, 0}; glDrawElements(GL_LINE_LOOP, 3, GL_UNSIGNED_BYTE, ix);
        dumpfb("11. DrawArrays triangle and DrawElements line loop", glRenderMode(GL_RENDER));
        glDisableClientState(GL_VERTEX_ARRAY);
    }
    /* 12. framebuffer untouched in feedback/select */
    {
        clear_all(); fbmode(GL_2D, 2); glRectf(0, 0, 64, 48); glRenderMode(GL_RENDER);
        glSelectBuffer(4096, sb); glRenderMode(GL_SELECT); glRectf(0, 0, 64, 48); glClear(GL_COLOR_BUFFER_BIT); glRenderMode(GL_RENDER);
        printf("12. after feedback/select rects: pixel %08x\n", rd32(5, 5));
    }
    ctx_close();
    return 0;
}
