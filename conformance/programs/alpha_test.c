/* alpha_test.c — GL_ALPHA_TEST and glAlphaFunc (§4.1.4): state, errors, attribute groups, display
 * lists, and which fragments pass, into an RGBA8 buffer.
 *
 * Image alpha_test (512x256, 8x4 tiles of 64x64, each cleared to (0.2, 0.2, 0.2, 0) first). Tiles
 * 0-23: a quad in pixel units whose alpha goes from 0 on the left to 1 on the right (every 8-bit
 * value in some pixel, the halfway values among them), colours varying, drawn with each of the
 * eight functions against references 0.5, 0.3 and 0.0 / 1.0 (ties of 8-bit rounding at 127.5 and
 * 76.5). Then: 24 alpha-failed fragments write no depth (a second quad behind, GL_LESS); 25 the
 * test with blending; 26 points of varying alpha; 27 a lit sphere with COLOR_MATERIAL alphas under a
 * perspective projection; 28 lines; 29 the test disabled again; 30 flat shading; 31 a display list.
 * Report: state queries, errors, the colour-buffer and enable groups, lists, and an FNV-1a hash of
 * each tile's RGBA bytes (exact). */
#include "../common.h"

#define W 512
#define H 256
#define TILE 64

static int tile_index;

static const GLfloat clear_color[4] = {0.2f, 0.2f, 0.2f, 0};

static void next_tile(void) { conf_grid_tile(tile_index, 8, TILE, clear_color); }

static void report_tile(void) { conf_report_grid_tile(tile_index++, 8, TILE); }

/* Alpha 0 at x = 0.5 to 1 at x = 63.5 (per pixel 1/63 apart: with the rows' small tilt every
 * 8-bit value is met), colours varying too. */
static void alpha_ramp(float z)
{
    glBegin(GL_QUADS);
    glColor4f(1.0f, 0.2f, 0.1f, -0.008f); glVertex3f(0, 0, z);
    glColor4f(0.1f, 0.9f, 0.3f, 1.008f); glVertex3f(TILE, 0, z);
    glColor4f(0.2f, 0.3f, 1.0f, 1.0f); glVertex3f(TILE, TILE, z);
    glColor4f(0.9f, 0.9f, 0.2f, 0.0f); glVertex3f(0, TILE, z);
    glEnd();
}

static void report_alpha_state(const char *prefix)
{
    char key[64];
    GLint func = -1, iref = -1;
    GLfloat ref = -1;
    glGetIntegerv(GL_ALPHA_TEST_FUNC, &func);
    glGetFloatv(GL_ALPHA_TEST_REF, &ref);
    glGetIntegerv(GL_ALPHA_TEST_REF, &iref);
    snprintf(key, sizeof key, "%s ALPHA_TEST_FUNC", prefix); report(key, "0x%x", (unsigned)func);
    snprintf(key, sizeof key, "%s ALPHA_TEST_REF", prefix); report(key, "%.6g %d", ref, iref);
    snprintf(key, sizeof key, "%s ALPHA_TEST enabled", prefix); report(key, "%d", glIsEnabled(GL_ALPHA_TEST));
}

int main(int argc, char **argv)
{
    conf_begin(argc, argv, W, H);
    report_open("alpha_test");

    /* ---- state ---- */
    report_alpha_state("default");
    glAlphaFunc(GL_GEQUAL, 0.25f);
    report_alpha_state("set");
    glAlphaFunc(GL_LESS, 1.5f);
    report_alpha_state("ref above 1");
    glAlphaFunc(GL_NOTEQUAL, -0.5f);
    report_alpha_state("ref below 0");
    report_errors_drain("errors after setting");
    glAlphaFunc(GL_ZERO, 0.5f);
    report_error("glAlphaFunc(ZERO)");
    glAlphaFunc(GL_ALWAYS + 1, 0.5f);
    report_error("glAlphaFunc(ALWAYS + 1)");
    report_alpha_state("after the errors");
    glBegin(GL_TRIANGLES);
    glAlphaFunc(GL_LESS, 0.5f);
    glEnd();
    report_error("glAlphaFunc inside Begin/End");
    glAlphaFunc(GL_GREATER, 0.75f);
    glEnable(GL_ALPHA_TEST);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glAlphaFunc(GL_NEVER, 0.1f);
    glDisable(GL_ALPHA_TEST);
    glPopAttrib();
    report_alpha_state("popped COLOR_BUFFER_BIT");
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_ALPHA_TEST);
    glAlphaFunc(GL_EQUAL, 0.2f);
    glPopAttrib();
    report_alpha_state("popped ENABLE_BIT");
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glAlphaFunc(GL_LEQUAL, 0.6f);
    glEnable(GL_ALPHA_TEST);
    alpha_ramp(0);
    glEndList();
    glDisable(GL_ALPHA_TEST);
    report_alpha_state("compiled, not run");
    report_errors_drain("errors after the state tests");

    /* ---- images ---- */
    static const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    static const float refs[3] = {0.5f, 0.3f, 0.0f};
    glEnable(GL_ALPHA_TEST);
    for (int r = 0; r < 3; r++) {
        for (int f = 0; f < 8; f++) {
            next_tile();
            /* the third row alternates 0 and 1 */
            float ref = r < 2 ? refs[r] : (f % 2 ? 1.0f : 0.0f);
            glAlphaFunc(funcs[f], ref);
            alpha_ramp(0);
            report_tile();
        }
    }
    /* 24: fragments the test discards write no depth. */
    next_tile();
    glEnable(GL_DEPTH_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    alpha_ramp(0.5f);
    glDisable(GL_ALPHA_TEST);
    glColor4f(0.1f, 0.1f, 0.9f, 1);
    glRectf(8, 8, 56, 56); /* z = 0: behind the ramp's z = -0.5 window depth... drawn where it failed */
    glEnable(GL_ALPHA_TEST);
    glDisable(GL_DEPTH_TEST);
    report_tile();
    /* 25: with blending. */
    next_tile();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glAlphaFunc(GL_LESS, 0.7f);
    alpha_ramp(0);
    glDisable(GL_BLEND);
    report_tile();
    /* 26: points. */
    next_tile();
    glAlphaFunc(GL_GEQUAL, 0.5f);
    glPointSize(3);
    glBegin(GL_POINTS);
    for (int i = 0; i < 256; i++) {
        glColor4f(1, (i % 16) / 15.0f, 0.5f, i / 255.0f);
        glVertex2f(2.5f + (i % 16) * 4, 2.5f + (i / 16) * 4);
    }
    glEnd();
    glPointSize(1);
    report_tile();
    /* 27: lit, COLOR_MATERIAL alphas, perspective. */
    next_tile();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40, 1, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0, 0, -6);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glAlphaFunc(GL_GREATER, 0.45f);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 16; i++) {
        float a = 6.2832f * i / 16;
        glColor4f(0.8f, 0.5f, 0.2f, 0.5f + 0.5f * sinf(3 * a));
        glNormal3f(cosf(a), 0.3f, sinf(a));
        glVertex3f(1.8f * cosf(a), -1.5f, 1.8f * sinf(a));
        glVertex3f(1.8f * cosf(a), 1.5f, 1.8f * sinf(a));
    }
    glEnd();
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    report_tile();
    /* 28: lines. */
    next_tile();
    glAlphaFunc(GL_LESS, 0.5f);
    glBegin(GL_LINES);
    for (int i = 0; i < 32; i++) {
        glColor4f(1, 1, 0, 0); glVertex2f(0.5f, 1.5f + 2 * i);
        glColor4f(0, 1, 1, 1); glVertex2f(63.5f, 1.5f + 2 * i);
    }
    glEnd();
    report_tile();
    /* 29: disabled. */
    next_tile();
    glAlphaFunc(GL_NEVER, 0);
    glDisable(GL_ALPHA_TEST);
    alpha_ramp(0);
    glEnable(GL_ALPHA_TEST);
    report_tile();
    /* 30: flat shading (the last vertex's alpha, 0: all fail GREATER 0). */
    next_tile();
    glShadeModel(GL_FLAT);
    glAlphaFunc(GL_GEQUAL, 0.0f);
    alpha_ramp(0);
    glShadeModel(GL_SMOOTH);
    report_tile();
    /* 31: the list. */
    next_tile();
    glCallList(list);
    report_tile();
    report_alpha_state("after the list");
    report_errors_drain("errors at the end");

    report_close();
    finish_and_write(conf_outdir, "alpha_test");
    return 0;
}
