/* scenes/spot_floor.c — a spot light on a floor of 32x32 GL_QUADS (per-vertex lighting, so tessellation matters).
 *
 * Output: <outdir>/spot_floor.ppm (+ .pam), 160x120, rows top-down.
 * Context: OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL), RGBA8 160x120, GL_DITHER disabled.
 * State, in call order:
 *   glViewport(0, 0, 160, 120); glClearColor(0.05, 0.05, 0.1, 1); glClear(COLOR | DEPTH); glEnable(GL_DEPTH_TEST)
 *   PROJECTION = gluPerspective(fovy 45, aspect 160/120 (as double 1.3333...), near 0.5, far 20)
 *   MODELVIEW = gluLookAt(eye (0,3,5), centre (0,0,0), up (0,1,0)); the light is set under this matrix:
 *   LIGHT0: AMBIENT (0,0,0,1), DIFFUSE (1,0.95,0.8,1), SPECULAR (1,1,1,1), POSITION (0.5, 2.5, 0.5, 1) (object
 *           space = world), SPOT_DIRECTION (-0.2, -1, -0.1) (object space, transformed by the lookAt's 3x3),
 *           SPOT_EXPONENT 8, SPOT_CUTOFF 35, CONSTANT 1, LINEAR 0.1, QUADRATIC 0.02; enabled; LIGHTING enabled
 *   LIGHT_MODEL_AMBIENT (0.1,0.1,0.1,1), LOCAL_VIEWER FALSE, TWO_SIDE FALSE
 *   Material (FRONT_AND_BACK): AMBIENT (0.3,0.3,0.3,1), DIFFUSE (0.6,0.7,0.6,1), SPECULAR (0.4,0.4,0.4,1),
 *           EMISSION (0,0,0,1), SHININESS 20
 *   Floor: y = 0, x and z in [-3, 3], n = 32 cells per side, glNormal3f(0,1,0) once before glBegin(GL_QUADS);
 *   for j = 0..31 (z), for i = 0..31 (x): xa = -3 + 6*i/32, xb = -3 + 6*(i+1)/32, za = -3 + 6*j/32,
 *   zb = -3 + 6*(j+1)/32 (float arithmetic, in that form); vertices in order (xa,0,za) (xa,0,zb) (xb,0,zb)
 *   (xb,0,za) — counter-clockwise seen from above. */
#include "../common.h"

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 160, 120);
    glClearColor(0.05f, 0.05f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 160.0 / 120.0, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 3, 5, 0, 0, 0, 0, 1, 0);
    GLfloat la[] = {0, 0, 0, 1}, ld[] = {1, 0.95f, 0.8f, 1}, ls[] = {1, 1, 1, 1};
    GLfloat lp[] = {0.5f, 2.5f, 0.5f, 1}, sd[] = {-0.2f, -1, -0.1f};
    glLightfv(GL_LIGHT0, GL_AMBIENT, la);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, ld);
    glLightfv(GL_LIGHT0, GL_SPECULAR, ls);
    glLightfv(GL_LIGHT0, GL_POSITION, lp);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, sd);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 8);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 35);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.1f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.02f);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    GLfloat lma[] = {0.1f, 0.1f, 0.1f, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lma);
    GLfloat ma[] = {0.3f, 0.3f, 0.3f, 1}, md[] = {0.6f, 0.7f, 0.6f, 1}, ms[] = {0.4f, 0.4f, 0.4f, 1},
            me[] = {0, 0, 0, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ma);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, md);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, ms);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, me);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);
    const int n = 32;
    glNormal3f(0, 1, 0);
    glBegin(GL_QUADS);
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            float xa = -3.0f + 6.0f * i / n, xb = -3.0f + 6.0f * (i + 1) / n;
            float za = -3.0f + 6.0f * j / n, zb = -3.0f + 6.0f * (j + 1) / n;
            glVertex3f(xa, 0, za);
            glVertex3f(xa, 0, zb);
            glVertex3f(xb, 0, zb);
            glVertex3f(xb, 0, za);
        }
    glEnd();
    finish_and_write(conf_outdir, "spot_floor");
    return 0;
}
