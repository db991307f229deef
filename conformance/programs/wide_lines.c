/* wide_lines.c — lit wide lines and points at every half width, where the rounding of the
 * width shows: llvmpipe rounds a line width half away from zero (2.5 draws 3 pixels wide).
 * Image wide_lines, 256x256 = 4x4 tiles of 64x64, widths 1.0, 1.5, ..., 8.5 (tile t: 1 + t/2),
 * gluPerspective(50, 1, 1, 20), LIGHT0 directional, specular material: in each tile a lit
 * GL_LINE_STRIP (a spiral), a GL_LINE_LOOP and two GL_LINES, smooth shaded.
 * Image wide_points, same tiles: lit GL_POINTS of size 1 + t/2 on a ring, and a few at
 * pixel centres and corners under a pixel ortho.
 * wide_lines.txt: GL_LINE_WIDTH and GL_POINT_SIZE as set (unrounded). */
#include "../common.h"

static void lit_scene_setup(void)
{
    GLfloat pos[4] = {1, 1, 2, 0}, spec[4] = {1, 1, 1, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30);
}

static void tile_view(int t)
{
    conf_tile(t % 4, t / 4, 4, 4);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50, 1, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -6);
    glRotatef(20.0f + 13.0f * t, 1, 1, 0);
}

/* Tile t's view, with line width (lines) or point size 1 + t/2, and its glGet value reported. */
static void size_tile(int t, int lines)
{
    float v = 1.0f + 0.5f * t;
    tile_view(t);
    if (lines) glLineWidth(v);
    else glPointSize(v);
    GLfloat got;
    glGetFloatv(lines ? GL_LINE_WIDTH : GL_POINT_SIZE, &got);
    char key[64];
    snprintf(key, sizeof key, "tile%d %s", t, lines ? "LINE_WIDTH" : "POINT_SIZE");
    report(key, "%.6g", got);
}

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 256, 256);
    glClearColor(0.1f, 0.1f, 0.2f, 1);
    glEnable(GL_DEPTH_TEST);
    lit_scene_setup();
    report_open("wide_lines");

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int t = 0; t < 16; t++) {
        size_tile(t, 1);
        glBegin(GL_LINE_STRIP);
        for (int i = 0; i < 25; i++) {
            float a = 0.5f * i;
            glNormal3f(cosf(a), sinf(a), 0.3f);
            glVertex3f(1.5f * cosf(a), 1.5f * sinf(a), 0.1f * i - 1);
        }
        glEnd();
        glBegin(GL_LINE_LOOP);
        for (int i = 0; i < 7; i++) {
            float a = 0.9f * i + 0.2f;
            glNormal3f(sinf(a), 0.4f, cosf(a));
            glVertex3f(2.2f * cosf(a), 0.6f * sinf(2 * a), 2.2f * sinf(a));
        }
        glEnd();
        glBegin(GL_LINES);
        glNormal3f(0, 0, 1); glVertex3f(-2.0f, -1.7f, 0.3f); glNormal3f(0.5f, 0.5f, 0.7f); glVertex3f(2.1f, -1.3f, -0.4f);
        glNormal3f(0, 1, 0); glVertex3f(-1.9f, 1.8f, 0.0f); glNormal3f(1, 0, 0); glVertex3f(-1.6f, -2.0f, 0.5f);
        glEnd();
    }
    finish_and_write(conf_outdir, "wide_lines");

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int t = 0; t < 16; t++) {
        size_tile(t, 0);
        glBegin(GL_POINTS);
        for (int i = 0; i < 9; i++) {
            float a = 0.7f * i;
            glNormal3f(cosf(a), sinf(a), 0.5f);
            glVertex3f(2 * cosf(a), 2 * sinf(a), 0.2f * i - 0.8f);
        }
        glEnd();
        /* Pixel centres and corners of the tile. */
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(0, 64, 0, 64, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glNormal3f(0, 0, 1);
        glBegin(GL_POINTS);
        glVertex2f(8.5f, 8.5f); glVertex2f(20.0f, 8.0f); glVertex2f(32.25f, 8.75f); glVertex2f(50.0f, 50.5f);
        glEnd();
    }
    finish_and_write(conf_outdir, "wide_points");
    report_close();
    return 0;
}
