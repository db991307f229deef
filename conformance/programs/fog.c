/* fog.c — GL_FOG (§3.10): glFog's state, errors, attribute groups and display lists, and the fogged
 * colours of lit and unlit primitives under a perspective projection.
 *
 * Image fog (512x256, 8x4 tiles of 64x64, each after its own clear to (0.1, 0.1, 0.1)), every tile
 * gluPerspective(50, 1, 0.5, 30) looking down -z:
 *  0-2   an unlit smooth quad tilted from 1.5 to 9 units away, colours per vertex, fog colour
 *        (0.6, 0.7, 0.8): LINEAR (start 2, end 8), EXP (density 0.35), EXP2 (density 0.25);
 *  3     a lit sphere (directional light, white specular) in LINEAR fog;
 *  4     the sphere under a positional light with a local viewer (the eye position computed) in EXP fog;
 *  5     the sphere flat-shaded in EXP2 fog;
 *  6     lines radiating into the distance, LINEAR;
 *  7     points of size 3, EXP;
 *  8     separate specular colour (a bright highlight: colour sum above 1), LINEAR;
 *  9     blending (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) of a half-transparent fogged quad, EXP;
 *  10    an unlit colour set before glBegin (one colour for the draw), EXP2;
 *  11    LINEAR with start = end;
 *  12    fog enabled, then disabled: no fog;
 *  13    a non-uniform modelview scale (the fog coordinate is the eye z, not the object z), LINEAR;
 *  14    glDrawElements of the quad with a colour array, EXP;
 *  15    a display list replaying the fog state and the quad, EXP2 with a dark fog colour.
 * Report: state queries, errors, the fog attribute group, display-list compilation, and an FNV-1a
 * hash of each tile's RGBA bytes (exact). */
#include "../common.h"

#define W 512
#define H 256
#define TILE 64

static int tile_index;

static const GLfloat clear_color[4] = {0.1f, 0.1f, 0.1f, 1};

static void next_tile(void)
{
    conf_grid_tile(tile_index, 8, TILE, clear_color);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50, 1, 0.5, 30);
    glMatrixMode(GL_MODELVIEW);
}

static void report_tile(void) { conf_report_grid_tile(tile_index++, 8, TILE); }

static const float quad[4][3] = {{-1.6f, -1.2f, -1.5f}, {1.6f, -1.2f, -1.5f}, {2.4f, 2.0f, -9.0f}, {-2.4f, 2.0f, -9.0f}};
static const float quad_colors[4][4] = {{1, 0.2f, 0.1f, 1}, {0.1f, 1, 0.3f, 1}, {0.2f, 0.3f, 1, 1}, {1, 1, 0.2f, 1}};

static void fog_params(GLenum mode, float density, float start, float end)
{
    glFogi(GL_FOG_MODE, (GLint)mode);
    glFogf(GL_FOG_DENSITY, density);
    glFogf(GL_FOG_START, start);
    glFogf(GL_FOG_END, end);
}

static void smooth_quad(void)
{
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; i++) { glColor4fv(quad_colors[i]); glVertex3fv(quad[i]); }
    glEnd();
}

static void lit_sphere(int positional, int separate_specular)
{
    GLfloat white[] = {1, 1, 1, 1}, red[] = {0.8f, 0.25f, 0.2f, 1};
    GLfloat dir[] = {0.4f, 0.6f, 1, 0}, pos[] = {1.5f, 2, 1, 1};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, positional ? pos : dir);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, positional);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, separate_specular ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 30);
    glPushMatrix();
    glTranslatef(0.2f, 0, -5.5f);
    glRotatef(25, 1, 0.5f, 0);
    conf_strip_sphere(2.2f, 24, 16);
    glPopMatrix();
    glDisable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 0);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
}

static void report_fog_state(const char *prefix)
{
    char key[64];
    GLint mode;
    GLfloat f[4];
    glGetIntegerv(GL_FOG_MODE, &mode);
    snprintf(key, sizeof key, "%s FOG_MODE", prefix); report(key, "0x%x", (unsigned)mode);
    glGetFloatv(GL_FOG_DENSITY, f); snprintf(key, sizeof key, "%s FOG_DENSITY", prefix); report_f(key, f, 1);
    glGetFloatv(GL_FOG_START, f); snprintf(key, sizeof key, "%s FOG_START", prefix); report_f(key, f, 1);
    glGetFloatv(GL_FOG_END, f); snprintf(key, sizeof key, "%s FOG_END", prefix); report_f(key, f, 1);
    glGetFloatv(GL_FOG_COLOR, f); snprintf(key, sizeof key, "%s FOG_COLOR", prefix); report_f(key, f, 4);
    glGetFloatv(GL_FOG_INDEX, f); snprintf(key, sizeof key, "%s FOG_INDEX", prefix); report_f(key, f, 1);
    snprintf(key, sizeof key, "%s FOG enabled", prefix); report(key, "%d", glIsEnabled(GL_FOG));
}

int main(int argc, char **argv)
{
    conf_begin(argc, argv, W, H);
    report_open("fog");
    glEnable(GL_DEPTH_TEST);

    /* ---- state ---- */
    report_fog_state("default");
    GLint src = -1, hint = -1;
    glGetIntegerv(GL_FOG_HINT, &hint);
    report("default FOG_HINT", "0x%x", (unsigned)hint);
    glGetIntegerv(0x8450 /* GL_FOG_COORD_SRC */, &src);
    report("default FOG_COORD_SRC", "0x%x", (unsigned)src);
    report_errors_drain("errors after the defaults");

    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogi(GL_FOG_START, 3);
    glFogf(GL_FOG_END, 7.5f);
    glFogf(GL_FOG_DENSITY, 0.125f);
    glFogf(GL_FOG_INDEX, 4.5f);
    GLfloat color[] = {2.0f, -1.0f, 0.5f, 0.25f};
    glFogfv(GL_FOG_COLOR, color);
    report_fog_state("set");
    GLint icolor[] = {0x7fffffff, 0, 0x40000000, -0x40000000};
    glFogiv(GL_FOG_COLOR, icolor);
    GLfloat fc[4];
    glGetFloatv(GL_FOG_COLOR, fc);
    report_f("FOG_COLOR from integers", fc, 4);
    GLint ic[4];
    glGetIntegerv(GL_FOG_COLOR, ic);
    report_i("FOG_COLOR as integers", ic, 4);
    glFogf(GL_FOG_MODE, (GLfloat)GL_EXP2);
    glGetIntegerv(GL_FOG_MODE, &src);
    report("FOG_MODE from glFogf", "0x%x", (unsigned)src);
    report_errors_drain("errors after setting");

    glFogi(GL_FOG_MODE, GL_ZERO);
    report_error("glFogi(FOG_MODE, ZERO)");
    glFogi(GL_FOG_MODE, GL_EXP + 7);
    report_error("glFogi(FOG_MODE, EXP + 7)");
    glFogf(GL_FOG_DENSITY, -0.5f);
    report_error("glFogf(FOG_DENSITY, -0.5)");
    glFogf(GL_FOG_DENSITY, 0.0f);
    report_error("glFogf(FOG_DENSITY, 0)");
    glFogf(0x1234, 1.0f);
    report_error("glFogf(0x1234)");
    glFogf(GL_FOG_COLOR, 0.5f);
    report_error("glFogf(FOG_COLOR)");
    glFogi(0x8450, 0x8451 /* GL_FOG_COORD */);
    report_error("glFogi(FOG_COORD_SRC, FOG_COORD)");
    glGetIntegerv(0x8450, &src);
    report("FOG_COORD_SRC after FOG_COORD", "0x%x", (unsigned)src);
    glFogi(0x8450, GL_ZERO);
    report_error("glFogi(FOG_COORD_SRC, ZERO)");
    glFogi(0x8450, 0x8452 /* GL_FRAGMENT_DEPTH */);
    report_error("glFogi(FOG_COORD_SRC, FRAGMENT_DEPTH)");
    glHint(GL_FOG_HINT, GL_NICEST);
    glGetIntegerv(GL_FOG_HINT, &hint);
    report("FOG_HINT", "0x%x", (unsigned)hint);
    glBegin(GL_TRIANGLES);
    glFogf(GL_FOG_START, 1);
    glEnd();
    report_error("glFogf inside Begin/End");
    report_fog_state("after the errors");

    /* FOG_BIT holds the fog state and its enable; ENABLE_BIT the enable. */
    glEnable(GL_FOG);
    glPushAttrib(GL_FOG_BIT);
    fog_params(GL_EXP, 0.9f, -1, 20);
    glDisable(GL_FOG);
    glPopAttrib();
    report_fog_state("popped FOG_BIT");
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_FOG);
    glFogf(GL_FOG_END, 11);
    glPopAttrib();
    report_fog_state("popped ENABLE_BIT");
    glDisable(GL_FOG);

    /* Display lists compile glFog. */
    GLuint list = glGenLists(2);
    glNewList(list, GL_COMPILE);
    fog_params(GL_EXP2, 0.2f, 0.5f, 14);
    GLfloat dark[] = {0.05f, 0.0f, 0.15f, 1};
    glFogfv(GL_FOG_COLOR, dark);
    glEnable(GL_FOG);
    smooth_quad();
    glEndList();
    report_fog_state("compiled, not run");
    report_errors_drain("errors after the state tests");

    /* ---- images ---- */
    GLfloat fog_color[] = {0.6f, 0.7f, 0.8f, 0.3f};
    glFogfv(GL_FOG_COLOR, fog_color);
    glEnable(GL_FOG);
    next_tile(); fog_params(GL_LINEAR, 1, 2, 8); smooth_quad(); report_tile();
    next_tile(); fog_params(GL_EXP, 0.35f, 0, 1); smooth_quad(); report_tile();
    next_tile(); fog_params(GL_EXP2, 0.25f, 0, 1); smooth_quad(); report_tile();
    next_tile(); fog_params(GL_LINEAR, 1, 3, 8.5f); lit_sphere(0, 0); report_tile();
    next_tile(); fog_params(GL_EXP, 0.2f, 0, 1); lit_sphere(1, 0); report_tile();
    next_tile(); fog_params(GL_EXP2, 0.18f, 0, 1); glShadeModel(GL_FLAT); lit_sphere(0, 0); glShadeModel(GL_SMOOTH); report_tile();
    next_tile(); fog_params(GL_LINEAR, 1, 1, 12);
    glBegin(GL_LINES);
    for (int i = 0; i < 24; i++) {
        float a = 0.2618f * i;
        glColor3f(1, 0.5f + 0.5f * cosf(a), 0.2f);
        glVertex3f(0.3f * cosf(a), 0.3f * sinf(a), -1.2f);
        glColor3f(0.2f, 0.4f, 1);
        glVertex3f(3.0f * cosf(a), 3.0f * sinf(a), -14.0f);
    }
    glEnd();
    report_tile();
    next_tile(); fog_params(GL_EXP, 0.3f, 0, 1); glPointSize(3);
    glBegin(GL_POINTS);
    for (int i = 0; i < 60; i++) {
        glColor3f((i % 5) / 4.0f, 1 - (i % 7) / 6.0f, 0.5f);
        glVertex3f(-2.0f + (i % 10) * 0.45f, -1.5f + (i / 10) * 0.6f, -1.0f - i * 0.2f);
    }
    glEnd();
    glPointSize(1);
    report_tile();
    next_tile(); fog_params(GL_LINEAR, 1, 2, 10); lit_sphere(0, 1); report_tile();
    next_tile(); fog_params(GL_EXP, 0.25f, 0, 1);
    smooth_quad();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBegin(GL_QUADS);
    glColor4f(0.9f, 0.1f, 0.6f, 0.5f);
    glVertex3f(-1.5f, -1.5f, -2.5f); glVertex3f(1.5f, -1.0f, -3.5f); glVertex3f(1.0f, 1.5f, -6.0f); glVertex3f(-1.0f, 1.0f, -4.0f);
    glEnd();
    glDisable(GL_BLEND);
    report_tile();
    next_tile(); fog_params(GL_EXP2, 0.3f, 0, 1);
    glColor3f(0.5f, 0.9f, 0.1f);
    glBegin(GL_QUADS); for (int i = 0; i < 4; i++) glVertex3fv(quad[i]); glEnd();
    report_tile();
    next_tile(); fog_params(GL_LINEAR, 1, 4, 4); smooth_quad(); report_tile();
    next_tile(); fog_params(GL_LINEAR, 1, 2, 8); glDisable(GL_FOG); smooth_quad(); glEnable(GL_FOG); report_tile();
    next_tile(); fog_params(GL_LINEAR, 1, 2, 9);
    glScalef(1.0f, 0.7f, 2.0f);
    glTranslatef(0, 0, 1.2f);
    smooth_quad();
    report_tile();
    next_tile(); fog_params(GL_EXP, 0.4f, 0, 1);
    {
        static const GLuint idx[4] = {0, 1, 2, 3};
        glVertexPointer(3, GL_FLOAT, 0, quad);
        glColorPointer(4, GL_FLOAT, 0, quad_colors);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glDrawElements(GL_QUADS, 4, GL_UNSIGNED_INT, idx);
        glDisableClientState(GL_COLOR_ARRAY);
        glDisableClientState(GL_VERTEX_ARRAY);
    }
    report_tile();
    next_tile(); glCallList(list); report_tile();
    report_fog_state("after the list");
    report_errors_drain("errors at the end");

    report_close();
    finish_and_write(conf_outdir, "fog");
    return 0;
}
