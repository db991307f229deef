/* blend_equation.c — glBlendEquation, glBlendColor and the constant blend factors (GL 1.2 imaging
 * subset, core in GL 1.4), glBlendFuncSeparate (1.4) and glBlendEquationSeparate (2.0), into an
 * RGBA8 buffer.
 *
 * Image blend_equation (512x256, 8x4 tiles of 64x64, glOrtho in pixels): in every tile a
 * destination drawn unblended, colours and alpha varying along x, then a source quad blended
 * over it, colours and alpha varying along y, so each tile holds 4096 (source, destination)
 * pairs. Tiles 0-19: the five equations (ADD, SUBTRACT, REVERSE_SUBTRACT, MIN, MAX) by four
 * factor pairs (SRC_ALPHA / ONE_MINUS_SRC_ALPHA, ONE / ONE, CONSTANT_COLOR /
 * ONE_MINUS_CONSTANT_COLOR, CONSTANT_ALPHA / ONE_MINUS_CONSTANT_ALPHA), blend colour
 * (0.2, 0.5, 0.9, 0.35); tiles 20-23 separate functions and equations; tiles 24-31 the blend
 * colour's conversion: 4096 points, each with its own glBlendColor, blended as
 * (CONSTANT_COLOR, ZERO) over white.
 * Report: an FNV-1a hash of each tile's RGBA bytes (exact), state queries, errors, the
 * colour-buffer attribute group and display lists. */
#define GL_GLEXT_PROTOTYPES
#include "../common.h"

#define W 512
#define H 256
#define TILE 64

static void tile_view(int t)
{
    glViewport((t % 8) * TILE, H - (t / 8 + 1) * TILE, TILE, TILE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, TILE, 0, TILE, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void destination(void)
{
    glDisable(GL_BLEND);
    glBegin(GL_QUADS);
    glColor4f(0.0f, 1.0f, 0.3f, 0.0f); glVertex2f(0, 0);
    glColor4f(1.0f, 0.0f, 0.8f, 1.0f); glVertex2f(TILE, 0);
    glColor4f(1.0f, 0.0f, 0.8f, 1.0f); glVertex2f(TILE, TILE);
    glColor4f(0.0f, 1.0f, 0.3f, 0.0f); glVertex2f(0, TILE);
    glEnd();
    glEnable(GL_BLEND);
}

static void source(void)
{
    glBegin(GL_QUADS);
    glColor4f(0.9f, 0.1f, 0.0f, 0.0f); glVertex2f(0, 0);
    glColor4f(0.9f, 0.1f, 0.0f, 0.0f); glVertex2f(TILE, 0);
    glColor4f(0.2f, 1.0f, 1.0f, 1.0f); glVertex2f(TILE, TILE);
    glColor4f(0.2f, 1.0f, 1.0f, 1.0f); glVertex2f(0, TILE);
    glEnd();
}

static void report_tile_hash(int t) { conf_report_grid_tile(t, 8, TILE); }

static void report_enum(const char *key, GLenum pname)
{
    GLint v = -1;
    glGetIntegerv(pname, &v);
    report(key, "0x%x", (unsigned)v);
}

int main(int argc, char **argv)
{
    conf_begin(argc, argv, W, H);
    report_open("blend_equation");
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);

    /* Defaults (Table 6.21 of GL 2.0). */
    report_enum("default BLEND_EQUATION", GL_BLEND_EQUATION);
    report_enum("default BLEND_EQUATION_ALPHA", GL_BLEND_EQUATION_ALPHA);
    report_enum("default BLEND_SRC_RGB", GL_BLEND_SRC_RGB);
    report_enum("default BLEND_DST_ALPHA", GL_BLEND_DST_ALPHA);
    GLfloat bc[4];
    glGetFloatv(GL_BLEND_COLOR, bc);
    report_f("default BLEND_COLOR", bc, 4);

    static const GLenum equations[5] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX};
    static const GLenum factors[4][2] = {
        {GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA},
        {GL_ONE, GL_ONE},
        {GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR},
        {GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA},
    };
    glBlendColor(0.2f, 0.5f, 0.9f, 0.35f);
    int t = 0;
    for (int e = 0; e < 5; e++) {
        for (int f = 0; f < 4; f++, t++) {
            tile_view(t);
            destination();
            glBlendEquation(equations[e]);
            glBlendFunc(factors[f][0], factors[f][1]);
            source();
        }
    }
    /* 20: separate functions, one equation. */
    tile_view(t); destination();
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    source(); t++;
    /* 21: one function, separate equations. */
    tile_view(t); destination();
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBlendEquationSeparate(GL_FUNC_ADD, GL_MAX);
    source(); t++;
    /* 22: both separate. */
    tile_view(t); destination();
    glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_DST_ALPHA);
    glBlendEquationSeparate(GL_FUNC_REVERSE_SUBTRACT, GL_FUNC_ADD);
    source(); t++;
    /* 23: the other factors with a constant: CONSTANT_ALPHA for RGB, SRC_ALPHA_SATURATE for the
     *     source, ONE_MINUS_CONSTANT_COLOR for the alpha. */
    tile_view(t); destination();
    glBlendFuncSeparate(GL_SRC_ALPHA_SATURATE, GL_CONSTANT_ALPHA, GL_ONE, GL_ONE_MINUS_CONSTANT_COLOR);
    glBlendEquationSeparate(GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT);
    source(); t++;

    /* 24-31: the blend colour's conversion to 8 bits. Over white with (CONSTANT_COLOR, ZERO),
     * ADD: each pixel is the blend colour as the blend stage holds it. 4096 colours: channel
     * values k/4095 and, for k < 256 in red of the second half, the ties (k + 0.5)/255. */
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_CONSTANT_COLOR, GL_ZERO);
    for (int tt = 24; tt < 32; tt++) {
        tile_view(tt);
        glDisable(GL_BLEND);
        glColor4f(1, 1, 1, 1);
        glRectf(0, 0, TILE, TILE);
        glEnable(GL_BLEND);
        glBegin(GL_POINTS);
        glEnd();
        for (int i = 0; i < 512; i++) {
            int k = (tt - 24) * 512 + i;
            float r = k / 4095.0f, g = (4095 - k) / 4095.0f, b = (k * 7 % 4096) / 4095.0f;
            float a = (k % 256 + 0.5f) / 255.0f;
            if (tt >= 28) r = ((k % 256) + 0.5f) / 255.0f;
            glBlendColor(r, g, b, a);
            glBegin(GL_POINTS);
            glVertex2f((i % 64) + 0.5f, (i / 64) * 8 + 0.5f);
            glEnd();
        }
    }
    glDisable(GL_BLEND);
    for (int i = 0; i < 32; i++) report_tile_hash(i);

    /* State: queries after separate calls, glBlendFunc setting both, the colour unclamped. */
    glBlendFuncSeparate(GL_SRC_COLOR, GL_DST_COLOR, GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA);
    glBlendEquationSeparate(GL_FUNC_SUBTRACT, GL_MIN);
    report_enum("BLEND_SRC", GL_BLEND_SRC);
    report_enum("BLEND_DST", GL_BLEND_DST);
    report_enum("BLEND_SRC_RGB", GL_BLEND_SRC_RGB);
    report_enum("BLEND_DST_RGB", GL_BLEND_DST_RGB);
    report_enum("BLEND_SRC_ALPHA", GL_BLEND_SRC_ALPHA);
    report_enum("BLEND_DST_ALPHA", GL_BLEND_DST_ALPHA);
    report_enum("BLEND_EQUATION", GL_BLEND_EQUATION);
    report_enum("BLEND_EQUATION_RGB", GL_BLEND_EQUATION_RGB);
    report_enum("BLEND_EQUATION_ALPHA", GL_BLEND_EQUATION_ALPHA);
    glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_CONSTANT_COLOR);
    glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
    report_enum("after glBlendFunc BLEND_SRC_ALPHA", GL_BLEND_SRC_ALPHA);
    report_enum("after glBlendFunc BLEND_DST_ALPHA", GL_BLEND_DST_ALPHA);
    report_enum("after glBlendEquation BLEND_EQUATION_ALPHA", GL_BLEND_EQUATION_ALPHA);
    glBlendColor(1.5f, -0.5f, 0.25f, 2.0f);
    glGetFloatv(GL_BLEND_COLOR, bc);
    report_f("BLEND_COLOR out of range", bc, 4);
    GLint bci[4];
    glGetIntegerv(GL_BLEND_COLOR, bci);
    report_i("BLEND_COLOR as integers", bci, 4);
    report_errors_drain("errors so far");

    /* Errors. */
    glBlendEquation(GL_ZERO);
    report_error("glBlendEquation(GL_ZERO)");
    glBlendEquation(GL_ONE);
    report_error("glBlendEquation(GL_ONE)");
    glBlendEquationSeparate(GL_FUNC_ADD, GL_SRC_ALPHA);
    report_error("glBlendEquationSeparate(ADD, SRC_ALPHA)");
    glBlendFunc(GL_CONSTANT_COLOR, GL_FUNC_ADD);
    report_error("glBlendFunc(CONSTANT_COLOR, FUNC_ADD)");
    glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_MIN);
    report_error("glBlendFuncSeparate(..., MIN)");
    glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_SRC_ALPHA_SATURATE);
    report_error("glBlendFunc(SATURATE, SATURATE)");
    report_enum("BLEND_DST after the errors", GL_BLEND_DST);
    report_enum("BLEND_EQUATION after the errors", GL_BLEND_EQUATION);
    glBegin(GL_TRIANGLES);
    glBlendEquation(GL_MAX);
    glEnd();
    report_error("glBlendEquation inside Begin/End");
    glBegin(GL_TRIANGLES);
    glBlendColor(0, 0, 0, 0);
    glEnd();
    report_error("glBlendColor inside Begin/End");

    /* GL_COLOR_BUFFER_BIT holds the equations, the four factors and the colour. */
    glBlendFuncSeparate(GL_ONE, GL_ZERO, GL_ZERO, GL_ONE);
    glBlendEquationSeparate(GL_MAX, GL_MIN);
    glBlendColor(0.1f, 0.2f, 0.3f, 0.4f);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glBlendFunc(GL_DST_COLOR, GL_SRC_COLOR);
    glBlendEquation(GL_FUNC_ADD);
    glBlendColor(0.9f, 0.9f, 0.9f, 0.9f);
    glPopAttrib();
    report_enum("popped BLEND_SRC_RGB", GL_BLEND_SRC_RGB);
    report_enum("popped BLEND_DST_ALPHA", GL_BLEND_DST_ALPHA);
    report_enum("popped BLEND_EQUATION_RGB", GL_BLEND_EQUATION_RGB);
    report_enum("popped BLEND_EQUATION_ALPHA", GL_BLEND_EQUATION_ALPHA);
    glGetFloatv(GL_BLEND_COLOR, bc);
    report_f("popped BLEND_COLOR", bc, 4);

    /* Display lists compile them. */
    glNewList(1, GL_COMPILE);
    glBlendEquation(GL_FUNC_SUBTRACT);
    glBlendColor(0.6f, 0.7f, 0.8f, 0.9f);
    glBlendFuncSeparate(GL_CONSTANT_COLOR, GL_ONE, GL_ONE, GL_ZERO);
    glBlendEquationSeparate(GL_FUNC_REVERSE_SUBTRACT, GL_MAX);
    glEndList();
    report_enum("compiled, not run: BLEND_EQUATION_RGB", GL_BLEND_EQUATION_RGB);
    glCallList(1);
    report_enum("list BLEND_EQUATION_RGB", GL_BLEND_EQUATION_RGB);
    report_enum("list BLEND_EQUATION_ALPHA", GL_BLEND_EQUATION_ALPHA);
    report_enum("list BLEND_SRC_RGB", GL_BLEND_SRC_RGB);
    glGetFloatv(GL_BLEND_COLOR, bc);
    report_f("list BLEND_COLOR", bc, 4);
    report_errors_drain("errors at the end");

    report_close();
    finish_and_write(conf_outdir, "blend_equation");
    return 0;
}
