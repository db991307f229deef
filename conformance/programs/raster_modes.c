/* raster_modes.c — culling, glPolygonMode, points and lines of width 1, glShadeModel.
 * Image cull, 256x64 = 4 tiles of 64x64, glOrtho(-1,1,-1,1,-1,1): each tile draws a CCW triangle (left, red) and a
 * CW triangle (right, green); 0 culling off; 1 CULL_FACE BACK; 2 FRONT; 3 FRONT_AND_BACK (nothing drawn; a point
 * and a line are drawn too and must survive culling). glFrontFace(CW) variant in image cull_cw (same layout).
 * Image polymode, 256x64 = 4 tiles, smooth colours, lighting ON for tiles 2-3 (LIGHT0 default, normal (0,0,1)):
 * 0 glPolygonMode(FRONT_AND_BACK, LINE) quad+triangle; 1 POINT; 2 FRONT LINE / BACK FILL with a CCW and a CW quad;
 * 3 FRONT POINT / BACK LINE with culling of FRONT (culling happens before the mode).
 * Image points_lines, 128x128, pixel ortho glOrtho(0,128,0,128,-1,1): points at pixel centres and at exact
 * pixel corners (integer coordinates), x-major/y-major/diagonal lines of width 1 (endpoints on centres and off),
 * LINE_STRIP, LINE_LOOP, horizontal and vertical lines on pixel edges, lines in flat and smooth shade model.
 * shade_model.txt: GL_SHADE_MODEL after each change, GL_POLYGON_MODE, GL_CULL_FACE_MODE. */
#include "../common.h"

static unsigned shade_model(void)
{
    GLint m;
    glGetIntegerv(GL_SHADE_MODEL, &m);
    return (unsigned)m;
}

static void tri_pair(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(-0.95f, -0.8f); glColor3f(1, 0.5f, 0); glVertex2f(-0.05f, -0.8f);
    glColor3f(1, 0, 0.5f); glVertex2f(-0.5f, 0.8f);
    glColor3f(0, 1, 0); glVertex2f(0.05f, -0.8f); glColor3f(0, 1, 0.5f); glVertex2f(0.5f, 0.8f);
    glColor3f(0.5f, 1, 0); glVertex2f(0.95f, -0.8f);
    glEnd();
}

static void cull_image(const char *name)
{
    static const GLenum modes[3] = {GL_BACK, GL_FRONT, GL_FRONT_AND_BACK};
    glClear(GL_COLOR_BUFFER_BIT);
    for (int t = 0; t < 4; t++) {
        conf_tile(t, 0, 4, 1);
        if (t == 0) glDisable(GL_CULL_FACE);
        else { glEnable(GL_CULL_FACE); glCullFace(modes[t - 1]); }
        tri_pair();
        glColor3f(1, 1, 1);
        glBegin(GL_POINTS); glVertex2f(0.01f, 0.91f); glEnd();
        glBegin(GL_LINES); glVertex2f(-0.9f, 0.9f); glVertex2f(-0.3f, 0.95f); glEnd();
        GLint cm;
        glGetIntegerv(GL_CULL_FACE_MODE, &cm);
        char key[64];
        snprintf(key, sizeof key, "%s tile%d CULL_FACE_MODE", name, t);
        report(key, "0x%04x", cm);
    }
    glDisable(GL_CULL_FACE);
    finish_and_write(conf_outdir, name);
}

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 256, 64);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    report_open("shade_model");
    cull_image("cull");
    glFrontFace(GL_CW);
    cull_image("cull_cw");
    glFrontFace(GL_CCW);

    glClear(GL_COLOR_BUFFER_BIT);
    for (int t = 0; t < 4; t++) {
        conf_tile(t, 0, 4, 1);
        switch (t) {
        case 0: glPolygonMode(GL_FRONT_AND_BACK, GL_LINE); break;
        case 1: glPolygonMode(GL_FRONT_AND_BACK, GL_POINT); break;
        case 2: glPolygonMode(GL_FRONT, GL_LINE); glPolygonMode(GL_BACK, GL_FILL);
            glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); break;
        case 3: glPolygonMode(GL_FRONT, GL_POINT); glPolygonMode(GL_BACK, GL_LINE);
            glEnable(GL_CULL_FACE); glCullFace(GL_FRONT); break;
        }
        glNormal3f(0, 0, 1);
        glBegin(GL_QUADS);
        glColor3f(1, 0, 0); glVertex2f(-0.9f, -0.9f); glColor3f(0, 1, 0); glVertex2f(-0.1f, -0.9f);
        glColor3f(0, 0, 1); glVertex2f(-0.1f, -0.1f); glColor3f(1, 1, 1); glVertex2f(-0.9f, -0.1f);
        glColor3f(1, 1, 0); glVertex2f(0.1f, 0.1f); glColor3f(0, 1, 1); glVertex2f(0.1f, 0.9f);   /* CW */
        glColor3f(1, 0, 1); glVertex2f(0.9f, 0.9f); glColor3f(1, 1, 1); glVertex2f(0.9f, 0.1f);
        glEnd();
        glBegin(GL_TRIANGLES);
        glColor3f(0.3f, 0.8f, 0.9f); glVertex2f(0.1f, -0.9f); glVertex2f(0.9f, -0.9f); glVertex2f(0.5f, -0.2f);
        glEnd();
        GLint pm[2];
        glGetIntegerv(GL_POLYGON_MODE, pm);
        char key[64];
        snprintf(key, sizeof key, "polymode tile%d POLYGON_MODE", t);
        report(key, "0x%04x 0x%04x", pm[0], pm[1]);
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_CULL_FACE);
    glDisable(GL_LIGHTING);
    finish_and_write(conf_outdir, "polymode");

    /* points and lines: a 128x128 view on the same 256x64 buffer is too small, so use a second context */
    OSMesaContext c2 = conf_create_context();
    conf_make_current(c2, 128, 128);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 128, 0, 128, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POINTS);
    for (int k = 0; k < 8; k++) {
        glColor3f(1, k / 8.0f, 0); glVertex2f(4.5f + 6 * k, 4.5f);   /* centres */
        glColor3f(0, 1, k / 8.0f); glVertex2f(4.0f + 6 * k, 10.0f);  /* corners */
        glColor3f(k / 8.0f, 0, 1); glVertex2f(4.3f + 6 * k, 16.7f);  /* arbitrary */
    }
    glEnd();
    glBegin(GL_LINES);
    glColor3f(1, 1, 1); glVertex2f(2.5f, 24.5f); glVertex2f(120.5f, 30.5f);      /* x-major, centres */
    glColor3f(1, 0, 0); glVertex2f(2.2f, 34.7f); glVertex2f(121.3f, 44.1f);      /* x-major, off-centre */
    glColor3f(0, 1, 0); glVertex2f(60.5f, 20.5f); glVertex2f(70.5f, 126.5f);     /* y-major */
    glColor3f(0, 0, 1); glVertex2f(80.0f, 20.0f); glVertex2f(120.0f, 60.0f);     /* exact diagonal on corners */
    glColor3f(1, 1, 0); glVertex2f(10.0f, 50.0f); glVertex2f(50.0f, 50.0f);      /* horizontal on pixel edge */
    glColor3f(0, 1, 1); glVertex2f(5.0f, 52.0f); glVertex2f(5.0f, 90.0f);        /* vertical on pixel edge */
    glColor3f(1, 0, 1); glVertex2f(100.5f, 100.5f); glVertex2f(90.5f, 70.5f);    /* right-to-left, downwards */
    glColor3f(1, 0.5f, 0); glVertex2f(30.5f, 60.5f); glVertex2f(30.5f, 60.5f);   /* zero length */
    glEnd();
    glShadeModel(GL_SMOOTH);
    report("after glShadeModel(SMOOTH)", "0x%04x", shade_model());
    glBegin(GL_LINE_STRIP);
    for (int k = 0; k < 6; k++) { glColor3f(k & 1, (k >> 1) & 1, 1 - (k & 1)); glVertex2f(10.5f + 8 * k, 100.5f + ((k & 1) ? 15 : 0)); }
    glEnd();
    glShadeModel(GL_FLAT);
    report("after glShadeModel(FLAT)", "0x%04x", shade_model());
    glBegin(GL_LINE_LOOP);
    glColor3f(1, 0, 0); glVertex2f(60.3f, 60.2f); glColor3f(0, 1, 0); glVertex2f(85.7f, 62.4f);
    glColor3f(0, 0, 1); glVertex2f(80.1f, 90.9f); glColor3f(1, 1, 1); glVertex2f(58.6f, 84.3f);
    glEnd();
    glPointSize(1);
    glLineWidth(1);
    finish_and_write(conf_outdir, "points_lines");
    report_errors_drain("errors at end");
    return 0;
}
