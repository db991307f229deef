/* depth_blend.c — depth test with all 8 functions and the depth mask; blending with common factors.
 * Image depth_funcs, 256x128 = 4x2 tiles of 64x64, glOrtho(-1,1,-1,1,-1,1), lighting off. Per tile: clear depth
 * to 1.0, draw a reference quad (the left 2/3, z = 0 -> window depth 0.5, grey) with GL_LESS, then the test quad
 * (the right 2/3, a z ramp from -0.5 at the bottom to +0.5 at the top, smooth red->yellow) with the tile's function:
 * NEVER, LESS, EQUAL, LEQUAL, GREATER, NOTEQUAL, GEQUAL, ALWAYS. A third, flat z=0 blue quad in the middle strip
 * tests EQUAL/LEQUAL/GEQUAL at exactly equal depth.
 * Image depth_mask (the same 256x128 buffer; tiles are the 64x64 squares at (0,64) and (64,64)): a near green quad
 * then a far magenta quad overlapping it; tile 0 draws the green one with glDepthMask(FALSE) (so magenta covers it),
 * tile 1 with TRUE (green stays in front). Also reports DEPTH_WRITEMASK and DEPTH_FUNC.
 * Image blend, 256x128 = 4x2 tiles: background a horizontal ramp (dest colour, alpha = 0.25+0.5*x); then a quad with
 * vertex colours and alpha 0.2..0.9 blended with: (SRC_ALPHA, ONE_MINUS_SRC_ALPHA), (ONE, ONE), (DST_COLOR, ZERO),
 * (ZERO, SRC_COLOR), (ONE_MINUS_DST_COLOR, ONE), (SRC_ALPHA, ONE), (DST_ALPHA, ONE_MINUS_DST_ALPHA),
 * (SRC_ALPHA_SATURATE, ONE). The .pam keeps the resulting alpha. */
#include "../common.h"

static void quad(float x0, float y0, float x1, float y1, float z0, float z1)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z0); glVertex3f(x1, y0, z0); glVertex3f(x1, y1, z1); glVertex3f(x0, y1, z1);
    glEnd();
}

int main(int argc, char **argv)
{
    OSMesaContext ctx = conf_begin(argc, argv, 256, 128);
    (void)ctx;
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    static const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_SCISSOR_TEST);
    report_open("depth_blend");
    for (int t = 0; t < 8; t++) {
        conf_tile(t % 4, t / 4, 4, 2);
        glScissor((t % 4) * 64, (1 - t / 4) * 64, 64, 64);
        glClearDepth(1.0);
        glClear(GL_DEPTH_BUFFER_BIT);
        glDepthFunc(GL_LESS);
        glColor3f(0.5f, 0.5f, 0.5f);
        quad(-0.95f, -0.95f, 0.35f, 0.95f, 0, 0);
        glDepthFunc(funcs[t]);
        glBegin(GL_QUADS);
        glColor3f(1, 0, 0); glVertex3f(-0.35f, -0.95f, -0.5f);
        glColor3f(1, 0, 0); glVertex3f(0.95f, -0.95f, -0.5f);
        glColor3f(1, 1, 0); glVertex3f(0.95f, 0.95f, 0.5f);
        glColor3f(1, 1, 0); glVertex3f(-0.35f, 0.95f, 0.5f);
        glEnd();
        glColor3f(0.2f, 0.4f, 1);
        quad(-0.7f, -0.2f, 0.7f, 0.2f, 0, 0);
        GLint df;
        glGetIntegerv(GL_DEPTH_FUNC, &df);
        char key[48];
        snprintf(key, sizeof key, "tile%d DEPTH_FUNC", t);
        report(key, "0x%04x", df);
    }
    glDisable(GL_SCISSOR_TEST);
    glDepthFunc(GL_LESS);
    finish_and_write(conf_outdir, "depth_funcs");

    /* depth mask: reuse the same context on a smaller view of the same buffer */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int t = 0; t < 2; t++) {
        glViewport(t * 64, 64, 64, 64);
        glDepthMask(t == 0 ? GL_FALSE : GL_TRUE);
        GLboolean wm;
        glGetBooleanv(GL_DEPTH_WRITEMASK, &wm);
        report(t == 0 ? "DEPTH_WRITEMASK tile0" : "DEPTH_WRITEMASK tile1", "%s", wm ? "TRUE" : "FALSE");
        glColor3f(0, 1, 0);
        quad(-0.8f, -0.8f, 0.3f, 0.3f, 0.5f, 0.5f);    /* near (window depth 0.25) */
        glDepthMask(GL_TRUE);
        glColor3f(1, 0, 1);
        quad(-0.3f, -0.3f, 0.8f, 0.8f, -0.5f, -0.5f);  /* far (window depth 0.75) */
    }
    finish_and_write(conf_outdir, "depth_mask");

    glDisable(GL_DEPTH_TEST);
    glViewport(0, 0, 256, 128);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    static const GLenum bf[8][2] = {
        {GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA}, {GL_ONE, GL_ONE}, {GL_DST_COLOR, GL_ZERO}, {GL_ZERO, GL_SRC_COLOR},
        {GL_ONE_MINUS_DST_COLOR, GL_ONE}, {GL_SRC_ALPHA, GL_ONE}, {GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA},
        {GL_SRC_ALPHA_SATURATE, GL_ONE}};
    for (int t = 0; t < 8; t++) {
        conf_tile(t % 4, t / 4, 4, 2);
        glDisable(GL_BLEND);
        glBegin(GL_QUADS);
        glColor4f(0.1f, 0.3f, 0.8f, 0.25f); glVertex2f(-1, -1);
        glColor4f(0.9f, 0.6f, 0.1f, 0.75f); glVertex2f(1, -1);
        glColor4f(0.9f, 0.6f, 0.1f, 0.75f); glVertex2f(1, 1);
        glColor4f(0.1f, 0.3f, 0.8f, 0.25f); glVertex2f(-1, 1);
        glEnd();
        glEnable(GL_BLEND);
        glBlendFunc(bf[t][0], bf[t][1]);
        glBegin(GL_TRIANGLES);
        glColor4f(1, 0, 0, 0.2f); glVertex2f(-0.9f, -0.9f);
        glColor4f(0, 1, 0, 0.6f); glVertex2f(0.9f, -0.7f);
        glColor4f(1, 1, 1, 0.9f); glVertex2f(0.0f, 0.9f);
        glEnd();
        GLint s, d;
        glGetIntegerv(GL_BLEND_SRC, &s);
        glGetIntegerv(GL_BLEND_DST, &d);
        char key[48];
        snprintf(key, sizeof key, "tile%d BLEND_SRC DST", t);
        report(key, "0x%04x 0x%04x", s, d);
    }
    glDisable(GL_BLEND);
    finish_and_write(conf_outdir, "blend");
    report_errors_drain("errors at end");
    return 0;
}
