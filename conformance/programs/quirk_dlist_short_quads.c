/* quirk_dlist_short_quads.c — a display list holding one incomplete quad.
 * §2.6.1: GL_QUADS and GL_QUAD_STRIP draw nothing from 3 vertices (a quad needs 4).
 * Mesa 22.3.6 llvmpipe (found by random_scenes): in immediate mode and from vertex arrays it draws
 * nothing, but a display list compiled from glBegin(GL_QUADS or GL_QUAD_STRIP) + 3 vertices draws
 * the triangle of those vertices. With 4 to 7 vertices lists and immediate mode agree. glimmer draws
 * nothing in every case (crates/glimmer/tests/display_list_runs.rs). Kept in its own program so the
 * deliberate difference can be listed in expected-differences.txt.
 * 64x32 image, 2 tiles: GL_QUADS, GL_QUAD_STRIP, each 3 vertices in a list (green), over the same
 * 3 vertices drawn in immediate mode first (red: nothing either way). */
#include "../common.h"

static void three(GLenum mode)
{
    glBegin(mode);
    glVertex2f(-0.8f, -0.8f);
    glVertex2f(0.8f, -0.6f);
    glVertex2f(0.0f, 0.8f);
    glEnd();
}

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 64, 32);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    const GLenum modes[2] = {GL_QUADS, GL_QUAD_STRIP};
    for (int k = 0; k < 2; k++) {
        conf_tile(k, 0, 2, 1);
        glColor3f(1, 0, 0);
        three(modes[k]);
        GLuint list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        glColor3f(0, 1, 0);
        three(modes[k]);
        glEndList();
        glCallList(list);
        glDeleteLists(list, 1);
    }
    conf_check_errors("quirk_dlist_short_quads");
    finish_and_write(conf_outdir, "quirk_dlist_short_quads");
    return 0;
}
