/* line_stipple.c — glLineStipple and GL_LINE_STIPPLE (§3.4.2): which pixels of a line a pattern
 * keeps, the counter through strips and loops, its restart per independent line, clipped, wide,
 * smooth, flat, perspective and depth-tested lines, polygons drawn as lines, lists, and the
 * state (factor clamping, LINE_BIT, ENABLE_BIT), into an RGBA8 buffer.
 *
 * Image line_stipple (512x256, 8x4 tiles of 64x64, each cleared first, pixel ortho per tile).
 * Tiles: 0-2 GL_LINES in every direction with factors 1, 2 and 3; 3 a line strip and a loop;
 * 4 smooth colours; 5 lines clipped by the tile's viewport; 6 wide lines; 7 a perspective
 * projection with depth test; 8 flat shading; 9 triangles in GL_LINE mode; 10 quads and a
 * polygon in GL_LINE mode; 11 a display list; 12 stipple disabled again; 13 lines at fractional
 * and half-integer positions; 14 a long strip through the tile and beyond it; 15 a triangle strip,
 * a fan and a quad strip in GL_LINE mode. Report: the
 * state, errors, and an FNV-1a hash of each tile's RGBA bytes (exact). */
#include "../common.h"

#define W 512
#define H 256
#define TILE 64

static int tile_index;

static const GLfloat clear_color[4] = {0.1f, 0.1f, 0.2f, 0};

static void next_tile(void) { conf_grid_tile(tile_index, 8, TILE, clear_color); }

static void report_tile(void) { conf_report_grid_tile(tile_index++, 8, TILE); }

static void report_stipple(const char *prefix)
{
    char key[96];
    GLint pattern = -1, repeat = -1;
    glGetIntegerv(GL_LINE_STIPPLE_PATTERN, &pattern);
    glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &repeat);
    snprintf(key, sizeof key, "%s LINE_STIPPLE_PATTERN REPEAT", prefix);
    report(key, "0x%x %d", (unsigned)pattern, repeat);
    snprintf(key, sizeof key, "%s LINE_STIPPLE enabled", prefix);
    report(key, "%d", glIsEnabled(GL_LINE_STIPPLE));
}

/* A fan of 16 lines from the tile's centre in every direction. */
static void star(void)
{
    glBegin(GL_LINES);
    for (int k = 0; k < 16; k++) {
        float a = k * 0.3927f + 0.05f;
        glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), 0.8f);
        glVertex2f(32.3f, 31.7f);
        glVertex2f(32.3f + 30 * cosf(a), 31.7f + 30 * sinf(a));
    }
    glEnd();
}

int main(int argc, char **argv)
{
    conf_begin(argc, argv, W, H);
    report_open("line_stipple");

    /* ---- state ---- */
    report_stipple("initial");
    glLineStipple(3, 0xA5F0);
    report_stipple("set 3 0xA5F0");
    glLineStipple(0, 0x1234);
    report_stipple("factor 0");
    glLineStipple(300, 0x1234);
    report_stipple("factor 300");
    glLineStipple(-5, 0xffff);
    report_stipple("factor -5");
    report_errors_drain("errors after setting");
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x0f0f);
    glPushAttrib(GL_LINE_BIT);
    glLineStipple(7, 0x1111);
    glDisable(GL_LINE_STIPPLE);
    glPopAttrib();
    report_stipple("popped LINE_BIT");
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_LINE_STIPPLE);
    glPopAttrib();
    report_stipple("popped ENABLE_BIT");
    glBegin(GL_LINES);
    glLineStipple(1, 0x00ff);
    glEnd();
    report_error("glLineStipple inside Begin/End");
    report_stipple("after the error");

    /* ---- images ---- */
    glEnable(GL_LINE_STIPPLE);
    const GLint factors[3] = {1, 2, 3};
    for (int f = 0; f < 3; f++) {
        next_tile();
        glLineStipple(factors[f], 0x3F27);
        star();
        report_tile();
    }
    /* 3: a strip and a loop: the counter goes on from segment to segment */
    next_tile();
    glLineStipple(1, 0x0F0F);
    glColor3f(1, 1, 0.3f);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < 8; i++) glVertex2f(3 + 8 * i, 5 + (i % 2) * 20 + 0.3f * i);
    glEnd();
    glLineStipple(2, 0x5F5F);
    glColor3f(0.3f, 1, 1);
    glBegin(GL_LINE_LOOP);
    glVertex2f(8, 36); glVertex2f(56, 38); glVertex2f(50, 60); glVertex2f(12, 58);
    glEnd();
    report_tile();
    /* 4: smooth colours */
    next_tile();
    glLineStipple(1, 0x6DB6);
    glBegin(GL_LINES);
    for (int i = 0; i < 8; i++) {
        glColor3f(1, 0, 0); glVertex2f(2, 4 + 7.5f * i);
        glColor3f(0, 0.5f, 1); glVertex2f(61.7f, 2 + 8 * i);
    }
    glEnd();
    report_tile();
    /* 5: clipped by the viewport: the pattern starts where the clipper cut */
    next_tile();
    glLineStipple(1, 0x0F0F);
    glBegin(GL_LINES);
    for (int i = 0; i < 8; i++) {
        glColor3f(1, 0.5f, 0.1f * i);
        glVertex2f(-13.3f - 3 * i, 4 + 7 * i);
        glVertex2f(70.2f + 2 * i, 10 + 6 * i);
    }
    glEnd();
    report_tile();
    /* 6: wide lines */
    next_tile();
    glLineWidth(3);
    glLineStipple(2, 0x33CC);
    star();
    glLineWidth(1);
    report_tile();
    /* 7: perspective, depth tested */
    next_tile();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50, 1, 0.5, 20);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    glLineStipple(1, 0x1C7F);
    glBegin(GL_LINES);
    for (int i = 0; i < 10; i++) {
        glColor3f(1, 0.1f * i, 0); glVertex3f(-0.6f + 0.12f * i, -0.6f, -1.5f);
        glColor3f(0, 0.1f * i, 1); glVertex3f(-0.5f + 0.2f * i, 1.4f, -9.0f);
        /* and one clipped by the frustum's left side */
        glColor3f(1, 0.1f * i, 0.5f); glVertex3f(-1.5f + 0.3f * i, -1.2f, -1.5f);
        glColor3f(0.5f, 0.1f * i, 1); glVertex3f(-0.5f + 0.2f * i, 1.4f, -9.0f);
    }
    glEnd();
    glDisable(GL_DEPTH_TEST);
    report_tile();
    /* 8: flat shading */
    next_tile();
    glShadeModel(GL_FLAT);
    glLineStipple(1, 0x00FF);
    star();
    glShadeModel(GL_SMOOTH);
    report_tile();
    /* 9: triangles drawn as lines */
    next_tile();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glLineStipple(1, 0x0FF0);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0.4f, 0.4f); glVertex2f(4, 4); glVertex2f(60, 8); glVertex2f(30, 30);
    glColor3f(0.4f, 1, 0.4f); glVertex2f(6, 34); glVertex2f(58, 36); glVertex2f(34, 61);
    glEnd();
    report_tile();
    /* 10: quads and a polygon drawn as lines */
    next_tile();
    glLineStipple(2, 0x3C3C);
    glBegin(GL_QUADS);
    glColor3f(1, 1, 0.4f); glVertex2f(4, 4); glVertex2f(28, 5); glVertex2f(27, 28); glVertex2f(5, 27);
    glColor3f(0.4f, 1, 1); glVertex2f(36, 4); glVertex2f(60, 5); glVertex2f(59, 28); glVertex2f(37, 27);
    glEnd();
    glBegin(GL_POLYGON);
    glColor3f(1, 0.5f, 1);
    for (int i = 0; i < 6; i++) glVertex2f(32 + 24 * cosf(i * 1.0472f), 46 + 14 * sinf(i * 1.0472f));
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    report_tile();
    /* 11: a display list */
    next_tile();
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glLineStipple(3, 0x5555);
    star();
    glEndList();
    report_stipple("tile 11 compiled");
    glCallList(list);
    report_stipple("tile 11 after the list");
    report_tile();
    /* 12: disabled */
    next_tile();
    glDisable(GL_LINE_STIPPLE);
    star();
    glEnable(GL_LINE_STIPPLE);
    report_tile();
    /* 13: fractional and half-integer endpoints */
    next_tile();
    glLineStipple(1, 0x3333);
    glColor3f(1, 1, 1);
    glBegin(GL_LINES);
    for (int i = 0; i < 8; i++) {
        float o = 0.25f * i;
        glVertex2f(1.5f + o, 2.5f + 7 * i); glVertex2f(40.5f + o, 5.5f + 7 * i + o);
        glVertex2f(50.5f + o, 2 + o); glVertex2f(47 + o, 62.5f - o);
    }
    glEnd();
    report_tile();
    /* 14: a long strip, in and out of the tile */
    next_tile();
    glLineStipple(1, 0x7E1F);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < 40; i++) {
        glColor3f(0.02f * i, 1 - 0.02f * i, 0.5f);
        glVertex2f(32 + 40 * cosf(i * 0.7f), 32 + 40 * sinf(i * 0.9f));
    }
    glEnd();
    report_tile();

    /* 15: a triangle strip, a fan and a quad strip drawn as lines */
    next_tile();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glLineStipple(1, 0x1F3F);
    glColor3f(1, 0.8f, 0.3f);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 6; i++) glVertex2f(3 + 11 * i, 4 + (i % 2) * 16);
    glEnd();
    glColor3f(0.3f, 0.8f, 1);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(16, 44);
    for (int i = 0; i < 5; i++) glVertex2f(16 + 14 * cosf(i * 0.6f), 44 + 14 * sinf(i * 0.6f));
    glEnd();
    glColor3f(0.8f, 1, 0.3f);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i < 4; i++) { glVertex2f(36 + 8 * i, 26); glVertex2f(37 + 8 * i, 60); }
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    report_tile();

    conf_check_errors("end");
    report_errors_drain("errors at the end");
    report_close();
    finish_and_write(conf_outdir, "line_stipple");
    return 0;
}
