/* scenes/red_in_blue.c — a red diffuse surface under a pure blue light renders black.
 *
 * Output: <outdir>/red_in_blue.ppm (+ .pam), 96x96, rows top-down.
 * Context: OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL), RGBA8 96x96, GL_DITHER disabled.
 * State, in call order:
 *   glViewport(0, 0, 96, 96); glClearColor(0.25, 0.25, 0.25, 1); glClear(COLOR | DEPTH); glEnable(GL_DEPTH_TEST)
 *   PROJECTION = glOrtho(-1, 1, -1, 1, -2, 2); MODELVIEW = identity (never changed)
 *   LIGHT0: AMBIENT (0,0,1,1), DIFFUSE (0,0,1,1), SPECULAR (0,0,1,1), POSITION (0.3, 0.5, 1, 0); enabled
 *   LIGHT_MODEL_AMBIENT (0,0,0,1) (so no scene ambient either); LIGHTING enabled
 *   Material (FRONT_AND_BACK): AMBIENT (1,0,0,1), DIFFUSE (1,0,0,1), SPECULAR (1,0,0,1), SHININESS 10,
 *   EMISSION (0,0,0,1)
 *   Geometry: 1) a GL_QUADS quad, normal (0,0,1), vertices (-0.9,-0.9,0) (0.1,-0.9,0) (0.1,0.1,0) (-0.9,0.1,0);
 *             2) gluSphere(q, 0.45, 16, 12) (GLU_SMOOTH, see lit_sphere.c for the tessellation) after
 *                glTranslatef(0.45, 0.45, 0).
 * Expected: every lit pixel (0,0,0) exactly (red material x blue light = 0 in all terms), background grey 64. */
#include "../common.h"

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 96, 96);
    glClearColor(0.25f, 0.25f, 0.25f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1, 1, -1, 1, -2, 2);
    glMatrixMode(GL_MODELVIEW);
    GLfloat blue[] = {0, 0, 1, 1}, lp[] = {0.3f, 0.5f, 1, 0}, black[] = {0, 0, 0, 1}, red[] = {1, 0, 0, 1};
    glLightfv(GL_LIGHT0, GL_AMBIENT, blue);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, blue);
    glLightfv(GL_LIGHT0, GL_SPECULAR, blue);
    glLightfv(GL_LIGHT0, GL_POSITION, lp);
    glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, red);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, red);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, red);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, black);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 10);
    glNormal3f(0, 0, 1);
    glBegin(GL_QUADS);
    glVertex3f(-0.9f, -0.9f, 0); glVertex3f(0.1f, -0.9f, 0); glVertex3f(0.1f, 0.1f, 0); glVertex3f(-0.9f, 0.1f, 0);
    glEnd();
    glTranslatef(0.45f, 0.45f, 0);
    GLUquadric *q = gluNewQuadric();
    gluSphere(q, 0.45, 16, 12);
    gluDeleteQuadric(q);
    finish_and_write(conf_outdir, "red_in_blue");
    return 0;
}
