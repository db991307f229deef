/* scissor.c — glScissor and GL_SCISSOR_TEST (§4.1.2), scissored glClear (§4.2.3).
 * Image scissor_clears, 256x128: a grey clear, then with the scissor test on 8 coloured clears of boxes that
 * do not line up with 64x64 tiles (one straddles four of them, one is partly outside the window, one has zero
 * width), a masked colour clear (green only) in a box, and a depth clear to 0.25 in a box revealed by a full-window
 * quad at depth 0.5 drawn with GL_LESS (it shows outside the depth-cleared box only).
 * Image scissor_draw, 256x128: lit smooth triangles (GL_LIGHT0, one directional light), 1- and 3-pixel lines and
 * 1- and 5-pixel points, each drawn across the edges of a scissor box; boxes partly outside the window (negative
 * x, height beyond the top); the same primitives once more without the scissor test in a strip for reference.
 * Image scissor_list, 128x64: display lists (GL_COMPILE) holding glScissor and glEnable(GL_SCISSOR_TEST), one
 * with a clear, one with a smooth triangle; the triangle list is called twice, translated and with a glScissor
 * between (the list's box wins).
 * Report: SCISSOR_BOX initially, after glScissor (also negative position, huge size), after errors (negative
 * width/height, inside Begin/End), after glPushAttrib/glPopAttrib of SCISSOR_BIT and ENABLE_BIT, after the list,
 * and after OSMesaMakeCurrent on a buffer of another size. */
#include "../common.h"

static void report_box(const char *key)
{
    GLint b[4];
    glGetIntegerv(GL_SCISSOR_BOX, b);
    report_i(key, b, 4);
    char k2[96];
    snprintf(k2, sizeof k2, "%s SCISSOR_TEST", key);
    report(k2, "%s", glIsEnabled(GL_SCISSOR_TEST) ? "TRUE" : "FALSE");
}

static void clear_box(int x, int y, int w, int h, float r, float g, float b)
{
    glScissor(x, y, w, h);
    glClearColor(r, g, b, 1);
    glClear(GL_COLOR_BUFFER_BIT);
}

/* Lit smooth triangles, lines and points centred on window pixel (cx, cy), in pixel coordinates. */
static void primitives(float cx, float cy)
{
    glEnable(GL_LIGHTING);
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0, 1);   glVertex2f(cx - 30.3f, cy - 25.7f);
    glNormal3f(0.6f, 0, 0.8f); glVertex2f(cx + 28.6f, cy - 20.2f);
    glNormal3f(0, 0.6f, 0.8f); glVertex2f(cx + 3.1f, cy + 27.9f);
    glNormal3f(-0.6f, 0, 0.8f); glVertex2f(cx - 12.4f, cy + 9.3f);
    glNormal3f(0, -0.6f, 0.8f); glVertex2f(cx - 29.2f, cy + 26.8f);
    glNormal3f(0, 0, 1);   glVertex2f(cx - 24.9f, cy - 3.6f);
    glEnd();
    glDisable(GL_LIGHTING);
    glBegin(GL_LINES);
    glColor3f(1, 1, 0); glVertex2f(cx - 31.2f, cy - 10.4f); glColor3f(0, 1, 1); glVertex2f(cx + 30.7f, cy + 12.1f);
    glColor3f(1, 0, 1); glVertex2f(cx + 20.5f, cy - 29.5f); glColor3f(1, 1, 1); glVertex2f(cx + 22.5f, cy + 30.5f);
    glEnd();
    glLineWidth(3);
    glBegin(GL_LINES);
    glColor3f(0, 1, 0); glVertex2f(cx - 30.5f, cy + 20.3f); glColor3f(0, 0, 1); glVertex2f(cx + 31.0f, cy - 1.7f);
    glEnd();
    glLineWidth(1);
    glBegin(GL_POINTS);
    for (int i = 0; i < 7; i++) {
        glColor3f(1, 0.5f, (float)i / 6);
        glVertex2f(cx - 30.0f + 10.0f * i + 0.3f, cy - 28.5f);
    }
    glEnd();
    glPointSize(5);
    glBegin(GL_POINTS);
    for (int i = 0; i < 7; i++) {
        glColor3f(0.5f, 1, (float)i / 6);
        glVertex2f(cx - 30.0f + 10.0f * i + 0.5f, cy + 28.5f);
    }
    glEnd();
    glPointSize(1);
}

int main(int argc, char **argv)
{
    OSMesaContext ctx = conf_begin(argc, argv, 256, 128);
    report_open("scissor");
    report_box("initial");

    /* ---- state and errors ---- */
    glScissor(3, 4, 50, 60);
    report_box("glScissor(3,4,50,60)");
    glScissor(1, 2, -1, 3); report_error("glScissor width -1");
    glScissor(1, 2, 3, -1); report_error("glScissor height -1");
    report_box("after negative sizes");
    glBegin(GL_TRIANGLES); glScissor(0, 0, 1, 1); glEnd(); report_error("glScissor inside Begin/End");
    report_box("after Begin/End");
    glScissor(-5, -7, 1000, 3000);
    report_box("glScissor(-5,-7,1000,3000)");
    glScissor(1, 2, 3, 4);
    glPushAttrib(GL_SCISSOR_BIT);
    glScissor(5, 6, 7, 8);
    glEnable(GL_SCISSOR_TEST);
    report_box("pushed SCISSOR_BIT, changed");
    glPopAttrib();
    report_box("popped SCISSOR_BIT");
    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(9, 9, 9, 9);
    glPopAttrib();
    report_box("popped ENABLE_BIT");
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glEnable(GL_SCISSOR_TEST);
    glScissor(11, 12, 13, 14);
    glPopAttrib();
    report_box("popped ALL_ATTRIB_BITS");
    conf_check_errors("state");

    /* ---- scissor_clears ---- */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 128, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.5f, 0.5f, 0.5f, 1);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    clear_box(5, 70, 50, 40, 1, 0, 0);
    clear_box(40, 30, 60, 50, 0, 1, 0);      /* straddles the tiles at x = 64, y = 64 */
    clear_box(-20, -10, 50, 30, 0, 0, 1);    /* partly outside, bottom left */
    clear_box(230, 100, 100, 100, 1, 1, 0);  /* partly outside, top right */
    clear_box(120, 5, 0, 100, 1, 0, 1);      /* zero width: nothing */
    clear_box(120, 5, 30, 0, 1, 0, 1);       /* zero height: nothing */
    clear_box(127, 63, 2, 2, 0, 1, 1);       /* 2x2 at the centre */
    clear_box(300, 10, 20, 20, 1, 1, 1);     /* entirely outside */
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_FALSE);
    clear_box(150, 10, 40, 100, 0.2f, 0.8f, 0.4f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    /* depth: clear a box to 0.25, then a quad at window depth 0.5 over it shows only outside the box */
    glScissor(195, 20, 45, 70);
    glClearDepth(0.25);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.1f, 0.2f, 0.9f);
    glBegin(GL_QUADS); /* z = 0 -> window depth 0.5 */
    glVertex3f(180, 0, 0); glVertex3f(256, 0, 0); glVertex3f(256, 95, 0); glVertex3f(180, 95, 0);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    glClearDepth(1.0);
    conf_check_errors("clears");
    finish_and_write(conf_outdir, "scissor_clears");

    /* ---- scissor_draw ---- */
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GLfloat dir[4] = {0.3f, 0.5f, 1, 0}, diff[4] = {0.9f, 0.7f, 0.4f, 1}, amb[4] = {0.1f, 0.1f, 0.2f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diff);
    glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
    glEnable(GL_LIGHT0);
    glEnable(GL_SCISSOR_TEST);
    glScissor(14, 78, 37, 29);       /* inside the window, cuts every primitive */
    primitives(32, 96);
    glScissor(-10, 70, 110, 1000);   /* negative x and beyond the top: clipped to the window */
    primitives(96, 96);
    glScissor(150, 20, 20, 20);      /* crosses no 64-tile edge */
    primitives(160, 32);
    glScissor(200, 30, 30, 6);       /* a thin strip */
    primitives(224, 32);
    glScissor(60, 50, 5, 0);         /* empty */
    primitives(64, 32);
    glDisable(GL_SCISSOR_TEST);
    primitives(224, 96);             /* reference, unscissored */
    conf_check_errors("draw");
    finish_and_write(conf_outdir, "scissor_draw");

    /* ---- scissor_list ---- */
    unsigned char *small = calloc(4, 128 * 64);
    conf_make_current_fmt(ctx, small, OSMESA_RGBA, 128, 64);
    report_box("after MakeCurrent 128x64");
    glViewport(0, 0, 128, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 128, 0, 64, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glScissor(0, 0, 128, 64);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    GLuint list = glGenLists(2);
    glNewList(list + 1, GL_COMPILE);
    glScissor(70, 10, 40, 30);
    glEnable(GL_SCISSOR_TEST);
    glClearColor(0.3f, 0.3f, 0.6f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEndList();
    glNewList(list, GL_COMPILE);
    glScissor(10, 8, 50, 40);
    glEnable(GL_SCISSOR_TEST);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(2.5f, 3.2f);
    glColor3f(0, 1, 0); glVertex2f(70.3f, 20.1f);
    glColor3f(0, 0, 1); glVertex2f(30.6f, 60.7f);
    glEnd();
    glEndList();
    report_box("after compiling the lists");
    glCallList(list + 1);
    report_box("after the clear list");
    glCallList(list);
    report_box("after glCallList");
    glTranslatef(30, 0, 0); /* the list's triangle moves; its box does not */
    glScissor(0, 0, 1, 1);
    glCallList(list);
    glDisable(GL_SCISSOR_TEST);
    conf_check_errors("list");
    finish_and_write(conf_outdir, "scissor_list");
    report_errors_drain("errors at end");
    report_close();
    return 0;
}
