/* polygon_stipple.c — glPolygonStipple and GL_POLYGON_STIPPLE (§3.5.2): the pattern's anchoring
 * at the window's lower left corner in a framebuffer whose height is not a multiple of 32, its
 * unpacking, what it applies to (filled polygons, not lines, points, unfilled polygons or
 * bitmaps), its state (glGetPolygonStipple with pack modes, the enable, POLYGON_BIT,
 * POLYGON_STIPPLE_BIT, ENABLE_BIT, display lists), into an RGBA8 buffer.
 *
 * Image polygon_stipple (320x200, 5x3 tiles of 64x64 from the top, 8 rows at the bottom left
 * over). Tiles: 0 a smooth quad over the whole tile; 1 a lit sphere under a perspective
 * projection with depth test; 2 lines, points and a polygon in GL_LINE mode (none stippled);
 * 3 the pattern unpacked with LSB_FIRST and alignment 1 with a row length; 4 blending; 5 flat
 * triangles of two patterns (glPolygonStipple between draws); 6 a display list holding the
 * pattern; 7 glRect; 8 stipple disabled again; 9 a bitmap (not stippled) over a stippled quad;
 * 10 culled back faces with two-sided lighting; 11 a quad over the whole framebuffer drawn last
 * (the anchoring over the whole height). Report: the pattern read back (default and pack modes),
 * the enable through the attribute groups, errors, and an FNV-1a hash of each tile's RGBA bytes
 * (exact). */
#define GL_GLEXT_PROTOTYPES
#include "../common.h"

#define W 320
#define H 200
#define TILE 64

static int tile_index;

static const GLfloat clear_color[4] = {0.1f, 0.1f, 0.2f, 0};

static void next_tile(void) { conf_grid_tile(tile_index, 5, TILE, clear_color); }

static void report_tile(void) { conf_report_grid_tile(tile_index++, 5, TILE); }

static void report_pattern(const char *key)
{
    GLubyte got[32 * 4];
    glGetPolygonStipple(got);
    unsigned h = 2166136261u;
    for (int i = 0; i < 128; i++) h = (h ^ got[i]) * 16777619u;
    report(key, "%08x %02x %02x %02x %02x", h, got[0], got[1], got[126], got[127]);
}

static void quad(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    glColor3f(1, 0.3f, 0.1f); glVertex2f(x0, y0);
    glColor3f(0.2f, 1, 0.3f); glVertex2f(x1, y0);
    glColor3f(0.2f, 0.4f, 1); glVertex2f(x1, y1);
    glColor3f(0.9f, 0.9f, 0.2f); glVertex2f(x0, y1);
    glEnd();
}

int main(int argc, char **argv)
{
    conf_begin(argc, argv, W, H);
    report_open("polygon_stipple");
    static GLubyte checker[128], stripes[128], fly[128], wide[40 * 32];
    for (int r = 0; r < 32; r++)
        for (int b = 0; b < 4; b++) {
            checker[4 * r + b] = (r / 4) % 2 ? 0xf0 : 0x0f;
            stripes[4 * r + b] = (GLubyte)(r % 3 == 0 ? 0xff : 0x11 << (b % 2));
            fly[4 * r + b] = (GLubyte)((r * 37 + b * 101) ^ (r << 2));
        }
    for (int i = 0; i < (int)sizeof wide; i++) wide[i] = (GLubyte)(i * 53 + 7);

    /* ---- state ---- */
    report_pattern("initial pattern");
    report("POLYGON_STIPPLE initially", "%d", glIsEnabled(GL_POLYGON_STIPPLE));
    glPolygonStipple(fly);
    report_pattern("set");
    glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
    report_pattern("read LSB first");
    glPixelStorei(GL_PACK_LSB_FIRST, GL_FALSE);
    glPushAttrib(GL_POLYGON_STIPPLE_BIT);
    glPolygonStipple(checker);
    report_pattern("changed after the push");
    glPopAttrib();
    report_pattern("popped POLYGON_STIPPLE_BIT");
    glEnable(GL_POLYGON_STIPPLE);
    glPushAttrib(GL_POLYGON_BIT);
    glDisable(GL_POLYGON_STIPPLE);
    glPopAttrib();
    report("popped POLYGON_BIT", "%d", glIsEnabled(GL_POLYGON_STIPPLE));
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_POLYGON_STIPPLE);
    glPopAttrib();
    report("popped ENABLE_BIT", "%d", glIsEnabled(GL_POLYGON_STIPPLE));
    glDisable(GL_POLYGON_STIPPLE);
    glBegin(GL_TRIANGLES);
    glPolygonStipple(checker);
    glEnd();
    report_error("glPolygonStipple inside Begin/End");
    glBegin(GL_TRIANGLES);
    {
        GLubyte dummy[128];
        glGetPolygonStipple(dummy);
    }
    glEnd();
    report_error("glGetPolygonStipple inside Begin/End");
    report_errors_drain("errors after the state tests");

    /* ---- images ---- */
    glEnable(GL_POLYGON_STIPPLE);
    glPolygonStipple(fly);
    /* 0: a smooth quad over the tile */
    next_tile();
    quad(0, 0, 64, 64);
    report_tile();
    /* 1: a lit sphere in perspective, depth tested */
    next_tile();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0, 0, -4);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    conf_sphere(1.2, 24, 16);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_LIGHTING);
    report_tile();
    /* 2: lines, points, an unfilled polygon: not stippled */
    next_tile();
    glColor3f(1, 1, 1);
    glBegin(GL_LINES);
    for (int i = 0; i < 8; i++) { glVertex2f(2, 2 + 7 * i); glVertex2f(60, 5 + 7 * i); }
    glEnd();
    glPointSize(3);
    glBegin(GL_POINTS);
    for (int i = 0; i < 10; i++) glVertex2f(5 + 6 * i, 60);
    glEnd();
    glPointSize(1);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    quad(10, 10, 50, 50);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    report_tile();
    /* 3: the pattern unpacked with LSB_FIRST, alignment 1, a row length of 40 and skips */
    next_tile();
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 40);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glPolygonStipple(wide);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    report_pattern("unpacked with modes");
    quad(0, 0, 64, 64);
    glPolygonStipple(fly);
    report_tile();
    /* 4: blending */
    next_tile();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1, 1, 0, 0.5f);
    glRectf(4, 4, 60, 60);
    glPolygonStipple(checker);
    glColor4f(0, 1, 1, 0.5f);
    glRectf(20, 20, 44, 44);
    glPolygonStipple(fly);
    glDisable(GL_BLEND);
    report_tile();
    /* 5: flat triangles of two patterns */
    next_tile();
    glShadeModel(GL_FLAT);
    glPolygonStipple(stripes);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0.5f); glVertex2f(2, 2); glVertex2f(62, 5); glVertex2f(30, 62);
    glEnd();
    glPolygonStipple(checker);
    glBegin(GL_TRIANGLES);
    glColor3f(0, 0.8f, 0.5f); glVertex2f(62, 62); glVertex2f(2, 58); glVertex2f(34, 2);
    glEnd();
    glShadeModel(GL_SMOOTH);
    report_tile();
    /* 6: a display list holding its pattern */
    next_tile();
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glPolygonStipple(stripes);
    quad(8, 8, 56, 56);
    glEndList();
    report_pattern("after compiling a list");
    glCallList(list);
    report_pattern("after the list");
    glPolygonStipple(fly);
    report_tile();
    /* 7: glRect */
    next_tile();
    glColor3f(0.6f, 0.2f, 1);
    glRectf(3.5f, 3.5f, 60.5f, 40.25f);
    report_tile();
    /* 8: disabled again */
    next_tile();
    glDisable(GL_POLYGON_STIPPLE);
    quad(0, 0, 64, 64);
    glEnable(GL_POLYGON_STIPPLE);
    report_tile();
    /* 9: a bitmap over a stippled quad: the bitmap is not stippled */
    next_tile();
    quad(0, 0, 64, 64);
    glColor3f(1, 1, 1);
    glRasterPos2i(8, 8);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBitmap(48, 40, 0, 0, 0, 0, wide);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    report_tile();
    /* 10: culled back faces, two-sided lighting */
    next_tile();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glNormal3f(0, 0, 1);
    glBegin(GL_TRIANGLES);
    glVertex2f(2, 2); glVertex2f(62, 2); glVertex2f(32, 40);
    glVertex2f(2, 62); glVertex2f(62, 62); glVertex2f(32, 24); /* clockwise: the back */
    glEnd();
    glEnable(GL_CULL_FACE);
    glTranslatef(0, 0, 0.5f);
    glBegin(GL_TRIANGLES);
    glVertex2f(10, 30); glVertex2f(54, 30); glVertex2f(32, 50);
    glVertex2f(10, 34); glVertex2f(54, 34); glVertex2f(32, 10);
    glEnd();
    glDisable(GL_CULL_FACE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glDisable(GL_LIGHTING);
    report_tile();
    /* 11: the whole framebuffer, last: the pattern's rows from the bottom row of the window */
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glPolygonStipple(checker);
    glColor3f(0.2f, 0.2f, 0.2f);
    glRectf(0, 0, W, H);
    glDisable(GL_BLEND);
    report_tile();

    conf_check_errors("end");
    report_errors_drain("errors at the end");
    report_close();
    finish_and_write(conf_outdir, "polygon_stipple");
    return 0;
}
