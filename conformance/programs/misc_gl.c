/* misc_gl.c — glRect*, glLoadTransposeMatrix / glMultTransposeMatrix (GL 1.3), glReadPixels formats.
 * Image misc, 128x128: glOrtho(0,128,0,128,-1,1); glRectf/glRecti/glRectd/glRects/glRectfv with different colours
 * (one with x1<x0, i.e. reversed winding, drawn with CULL_FACE BACK off and then on), lit glRect with LIGHT0
 * (normal (0,0,1)); a triangle drawn under a modelview loaded with glLoadTransposeMatrixf (translate+shear).
 * misc_gl.txt: matrices after glLoadTransposeMatrixf/d and glMultTransposeMatrixf/d (as glGetFloatv and via
 * GL_TRANSPOSE_MODELVIEW_MATRIX), glReadPixels of 4 chosen pixels as GL_RGBA/GL_RGB/GL_BGRA with
 * GL_UNSIGNED_BYTE and GL_FLOAT (flat-coloured areas only, so the values are exact), GL_PACK_ALIGNMENT effects on a 3x2 GL_RGB read.
 * Image rect_split, 128x128, perspective, depth test: glRect is Mesa's Begin(GL_QUADS), not a GL_POLYGON: a
 * coplanar glRecti drawn over a glRectf (the depth ties show the split diagonal), a flat-shaded glRectf lit by
 * a positional light (the quad's provoking vertex is its fourth corner), and a smooth lit one (local viewer). */
#include "../common.h"

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 128, 128);
    report_open("misc_gl");
    glClearColor(0.2f, 0.1f, 0.05f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 128, 0, 128, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glColor3f(1, 0, 0); glRectf(4.5f, 4.5f, 40.2f, 30.7f);
    glColor3f(0, 1, 0); glRecti(44, 4, 80, 30);
    glColor3f(0, 0, 1); glRectd(84.25, 4.75, 124.5, 30.25);
    glColor4f(1, 1, 0, 0.25f); glRects(4, 34, 40, 60);
    { GLfloat a[2] = {44.3f, 34.6f}, b[2] = {80.1f, 60.9f}; glColor3f(0, 1, 1); glRectfv(a, b); }
    glColor3f(1, 0, 1); glRectf(124, 34, 84, 60);           /* reversed: clockwise */
    glEnable(GL_CULL_FACE);
    glColor3f(1, 1, 1); glRectf(40, 64, 4, 90);             /* reversed + culled: invisible */
    glRectf(44, 64, 80, 90);                                /* CCW: visible */
    glDisable(GL_CULL_FACE);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    { GLfloat lp[] = {0.5f, 0.5f, 1, 0}; glLightfv(GL_LIGHT0, GL_POSITION, lp); }
    glNormal3f(0, 0, 1);
    glRectf(84, 64, 124, 90);
    glDisable(GL_LIGHTING);

    /* row-major (transpose) matrix: translate (8, 96) and shear x += 0.5*y */
    GLfloat tm[16] = {1, 0.5f, 0, 8,
                      0, 1, 0, 96,
                      0, 0, 1, 0,
                      0, 0, 0, 1};
    glLoadTransposeMatrixf(tm);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0.5f, 0); glVertex2f(0, 0); glColor3f(0, 0.5f, 1); glVertex2f(30, 0); glColor3f(0.5f, 1, 0); glVertex2f(0, 28);
    glEnd();
    GLfloat m[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, m); report_f("after glLoadTransposeMatrixf: MODELVIEW_MATRIX", m, 16);
    glGetFloatv(GL_TRANSPOSE_MODELVIEW_MATRIX, m); report_f("after glLoadTransposeMatrixf: TRANSPOSE_MODELVIEW", m, 16);
    GLdouble td[16] = {2, 0, 0, 1, 0, 3, 0, 2, 0, 0, 4, 3, 0, 0, 0, 1};
    glMultTransposeMatrixd(td);
    glGetFloatv(GL_MODELVIEW_MATRIX, m); report_f("after glMultTransposeMatrixd: MODELVIEW_MATRIX", m, 16);
    glLoadTransposeMatrixd(td);
    glMultTransposeMatrixf(tm);
    glGetFloatv(GL_MODELVIEW_MATRIX, m); report_f("LoadTransposed(td)*MultTransposef(tm)", m, 16);
    { GLdouble dm[16]; glGetDoublev(GL_TRANSPOSE_MODELVIEW_MATRIX, dm); report_d("  as TRANSPOSE (double)", dm, 16); }
    glLoadIdentity();
    glFinish();

    static const int px[4][2] = {{10, 10}, {60, 20}, {100, 20}, {20, 45}};
    for (int k = 0; k < 4; k++) {
        char key[96];
        GLubyte ub[4]; GLfloat fl[4];
        glReadPixels(px[k][0], px[k][1], 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, ub);
        snprintf(key, sizeof key, "pixel(%d,%d) RGBA UNSIGNED_BYTE", px[k][0], px[k][1]);
        report(key, "%d %d %d %d", ub[0], ub[1], ub[2], ub[3]);
        glReadPixels(px[k][0], px[k][1], 1, 1, GL_RGB, GL_UNSIGNED_BYTE, ub);
        snprintf(key, sizeof key, "pixel(%d,%d) RGB UNSIGNED_BYTE", px[k][0], px[k][1]);
        report(key, "%d %d %d", ub[0], ub[1], ub[2]);
        glReadPixels(px[k][0], px[k][1], 1, 1, GL_BGRA, GL_UNSIGNED_BYTE, ub);
        snprintf(key, sizeof key, "pixel(%d,%d) BGRA UNSIGNED_BYTE", px[k][0], px[k][1]);
        report(key, "%d %d %d %d", ub[0], ub[1], ub[2], ub[3]);
        glReadPixels(px[k][0], px[k][1], 1, 1, GL_RGBA, GL_FLOAT, fl);
        snprintf(key, sizeof key, "pixel(%d,%d) RGBA FLOAT", px[k][0], px[k][1]);
        report_f(key, fl, 4);
        glReadPixels(px[k][0], px[k][1], 1, 1, GL_RGB, GL_FLOAT, fl);
        snprintf(key, sizeof key, "pixel(%d,%d) RGB FLOAT", px[k][0], px[k][1]);
        report_f(key, fl, 3);
        glReadPixels(px[k][0], px[k][1], 1, 1, GL_BGRA, GL_FLOAT, fl);
        snprintf(key, sizeof key, "pixel(%d,%d) BGRA FLOAT", px[k][0], px[k][1]);
        report_f(key, fl, 4);
    }
    {
        /* 3x2 RGB block: rows are 9 bytes, padded to 12 with PACK_ALIGNMENT 4 (default), 9 with 1 */
        GLubyte blk[32];
        memset(blk, 0xAB, sizeof blk);
        glReadPixels(2, 2, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, blk);
        char line[256] = "";
        for (int k = 0; k < 24; k++) snprintf(line + strlen(line), sizeof line - strlen(line), "%d ", blk[k]);
        report("3x2 RGB block, PACK_ALIGNMENT 4 (24 bytes)", "%s", line);
        memset(blk, 0xAB, sizeof blk);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(2, 2, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, blk);
        line[0] = 0;
        for (int k = 0; k < 24; k++) snprintf(line + strlen(line), sizeof line - strlen(line), "%d ", blk[k]);
        report("3x2 RGB block, PACK_ALIGNMENT 1 (24 bytes)", "%s", line);
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
    }
    report_errors_drain("errors at end");
    finish_and_write(conf_outdir, "misc");

    glDisable(GL_CULL_FACE);
    glClearColor(0.1f, 0.1f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50, 1, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    GLfloat near_corner[4] = {-1.5f, -1.5f, -4.0f, 1}, white[4] = {1, 1, 1, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, near_corner);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.3f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);
    glNormal3f(0, 0, 1);
    glPushMatrix();
    glTranslatef(0, 0, -6);
    glRotatef(72, 1, 1, 0);
    glRectf(-1.5f, -1, 1, 1.2f);
    glNormal3f(0.3f, 0.3f, 0.9f);
    glRecti(-2, -2, 0, 0);
    glPopMatrix();
    glShadeModel(GL_FLAT);
    glNormal3f(0.2f, 0.1f, 1);
    glPushMatrix();
    glTranslatef(1.2f, 1.0f, -5);
    glRotatef(-30, 0, 1, 0);
    glRectf(-0.8f, -0.8f, 0.9f, 0.7f);
    glPopMatrix();
    glShadeModel(GL_SMOOTH);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glPushMatrix();
    glTranslatef(-1.3f, 1.1f, -5);
    glRotatef(35, 1, 0, 0);
    glRectd(-0.8, -0.6, 0.7, 0.8);
    glPopMatrix();
    finish_and_write(conf_outdir, "rect_split");
    return 0;
}
