/* quirk_colormat_latch.c — when does glEnable(GL_COLOR_MATERIAL) copy the current colour into the material?
 * Spec (§2.14.3): while enabled, the selected material parameters track the current colour, so enabling latches it.
 * Mesa 22 llvmpipe (found while writing this suite): glMaterial outside Begin/End is buffered; if a glMaterial of
 * that parameter is still pending (no glGet*, no draw since) when glEnable(GL_COLOR_MATERIAL) latches, the pending
 * glMaterial value wins (case C: the material stays 0.8 grey until the next glColor). When the glMaterial was already
 * flushed (case B: a glGetMaterialfv in between) the latch works as the spec says. Kept in its own program so a
 * deliberate deviation can be listed in expected-differences.txt without hiding anything else.
 * 192x64 image, 3 tiles of 64x64; each: glOrtho(-1,1,-1,1,-1,1), LIGHT0 default (directional (0,0,1)), a quad
 * [-0.9,0.9]^2 with normal (0,0,1), NO glColor inside the draw.
 * Tile 0 (case A): fresh defaults, glColor3f(0.2,0.9,0.2), glColorMaterial(F&B, DIFFUSE), glEnable, glDisable, draw.
 * Tile 1 (case B): glMaterialfv(F&B, DIFFUSE, 0.8 grey), glGetMaterialfv, then the same sequence as case A.
 * Tile 2 (case C): glMaterialfv(F&B, DIFFUSE, 0.8 grey), glColor3f(0.1,0.2,0.3), glEnable (mode DIFFUSE), draw.
 * Then glColor3f(0.5,0.4,0.3) (tracking after a real glColor).
 * quirk_colormat_latch.txt: glGetMaterialfv(FRONT, DIFFUSE) after each step. */
#include "../common.h"

static void quad(void)
{
    glNormal3f(0, 0, 1);
    glBegin(GL_QUADS);
    glVertex2f(-0.9f, -0.9f); glVertex2f(0.9f, -0.9f); glVertex2f(0.9f, 0.9f); glVertex2f(-0.9f, 0.9f);
    glEnd();
}

static void rep(const char *key)
{
    GLfloat m[4];
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, m);
    report_f(key, m, 4);
}

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 192, 64);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    report_open("quirk_colormat_latch");
    GLfloat grey[] = {0.8f, 0.8f, 0.8f, 1};

    conf_tile(0, 0, 3, 1);
    glColor3f(0.2f, 0.9f, 0.2f);
    glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    rep("A after enable");
    glDisable(GL_COLOR_MATERIAL);
    rep("A after disable");
    quad();
    rep("A after draw");

    conf_tile(1, 0, 3, 1);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, grey);
    rep("B after glMaterial");
    glColor3f(0.2f, 0.9f, 0.2f);
    glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    rep("B after enable");
    glDisable(GL_COLOR_MATERIAL);
    rep("B after disable");
    quad();
    rep("B after draw");

    conf_tile(2, 0, 3, 1);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, grey);
    glColor3f(0.1f, 0.2f, 0.3f);
    glEnable(GL_COLOR_MATERIAL);
    quad();
    rep("C after enable and draw");
    glColor3f(0.5f, 0.4f, 0.3f);
    rep("C after glColor");
    glDisable(GL_COLOR_MATERIAL);
    report_errors_drain("errors at end");
    finish_and_write(conf_outdir, "quirk_colormat_latch");
    return 0;
}
