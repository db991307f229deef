/* quirk_draw_buffer_none.c — drawing after a draw with glDrawBuffer(GL_NONE).
 * Mesa 22.3.6 llvmpipe (found while writing draw_buffer.c): after a primitive is drawn with DRAW_BUFFER NONE, a
 * later glClear followed by a primitive with DRAW_BUFFER FRONT leaves the primitive's pixels wrong: in repeated
 * runs of the same program they hold either the colour from before the clear or the colour of the primitive
 * drawn with NONE (1, 0, 0.05) — nondeterministic. Without the clear in between, the primitive is drawn right.
 * glimmer draws what the spec says (the NONE primitive writes no colour; the clear and the later primitive land).
 * 16x16 RGBA, identity matrices: clear blue; NONE: red glRectf(-1,-1,1,1); FRONT: clear cyan, green
 * glRectf(0,0,1,1) (the upper-right quarter). Image quirk_draw_buffer_none: expected cyan with a green quarter. */
#include "../common.h"

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 16, 16);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawBuffer(GL_NONE);
    glColor3f(1, 0, 0.05f);
    glRectf(-1, -1, 1, 1);
    glDrawBuffer(GL_FRONT);
    glClearColor(0, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0, 1, 0);
    glRectf(0, 0, 1, 1);
    conf_check_errors("drawing");
    finish_and_write(conf_outdir, "quirk_draw_buffer_none");
    return 0;
}
