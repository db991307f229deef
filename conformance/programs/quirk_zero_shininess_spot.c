/* quirk_zero_shininess_spot.c — the specular term of a spot or attenuated light when every
 * shininess is 0.
 * §2.14.1: the specular factor is f·(n⊙ĥ)^srm with srm = 0, i.e. 1 wherever n·VP > 0 (and n·ĥ > 0).
 * Mesa 22.3.6 llvmpipe (found by random_scenes; ffvertex_prog.c with material_shininess_is_zero):
 * for a light without attenuation or spot it uses (n·VP > 0), as GL; for a spot light or a
 * positional light with attenuation it puts n·VP in every input of its LIT, and so takes
 * (n·VP)^(n·VP): 0.26^0.26 = 0.70 instead of 1. glimmer follows the spec
 * (crates/lighting/tests/edge_cases.rs). Kept in its own program so the deliberate difference can be
 * listed in expected-differences.txt.
 * 96x32 image, 3 tiles, each a flat-shaded sphere of quad strips lit only by its specular term
 * (white material specular, shininess 0): a directional light (the two agree), a positional light
 * with attenuation, a spot light. */
#include "../common.h"

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 96, 32);
    glClearColor(0, 0, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glShadeModel(GL_FLAT);
    const GLfloat black[4] = {0, 0, 0, 1}, white[4] = {1, 1, 1, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, black);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, black);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, black);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.2, 1.2, -1.2, 1.2, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    for (int k = 0; k < 3; k++) {
        conf_tile(k, 0, 3, 1);
        glLoadIdentity();
        const GLfloat directional[4] = {0.5f, 0.5f, 1, 0}, positional[4] = {1.5f, 1, 2, 1};
        glLightfv(GL_LIGHT0, GL_POSITION, k == 0 ? directional : positional);
        glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, k == 1 ? 2.0f : 1.0f);
        const GLfloat dir[3] = {-1.5f, -1, -2};
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, k == 2 ? 60.0f : 180.0f);
        conf_strip_sphere(0.9f, 24, 16);
    }
    conf_check_errors("quirk_zero_shininess_spot");
    finish_and_write(conf_outdir, "quirk_zero_shininess_spot");
    return 0;
}
