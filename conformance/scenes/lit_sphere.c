/* scenes/lit_sphere.c — a lit, specular sphere (reference for the Rust engine tests).
 *
 * Output: <outdir>/lit_sphere.ppm (+ .pam), 128x128, rows top-down.
 * Context: OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL), RGBA8 buffer 128x128, GL_DITHER disabled.
 * State, in call order:
 *   glViewport(0, 0, 128, 128)
 *   glClearColor(0, 0, 0, 1); glClearDepth(1); glClear(COLOR | DEPTH)
 *   glEnable(GL_DEPTH_TEST) (glDepthFunc GL_LESS, default); glShadeModel(GL_SMOOTH) (default)
 *   PROJECTION = gluPerspective(fovy 30, aspect 1, near 1, far 10)
 *   MODELVIEW = identity when the light is set:
 *     LIGHT0: AMBIENT (0,0,0,1), DIFFUSE (1,1,1,1), SPECULAR (1,1,1,1), POSITION (1,1,2,0) (directional,
 *             eye space), spot/attenuation defaults; glEnable(GL_LIGHT0); glEnable(GL_LIGHTING)
 *   LIGHT_MODEL: AMBIENT (0.2,0.2,0.2,1), LOCAL_VIEWER FALSE, TWO_SIDE FALSE, SINGLE_COLOR (all defaults)
 *   Material (GL_FRONT_AND_BACK): AMBIENT (0.1,0.1,0.1,1), DIFFUSE (0.8,0.3,0.2,1), SPECULAR (0.9,0.9,0.9,1),
 *             EMISSION (0,0,0,1), SHININESS 40
 *   then glTranslatef(0, 0, -4)  => MODELVIEW = translation (0,0,-4); NORMALIZE off (normals are unit)
 *   gluSphere(q, radius 1.0, slices 32, stacks 24), q = gluNewQuadric() defaults: GLU_FILL, GLU_SMOOTH,
 *   GLU_OUTSIDE, no texture.
 * GLU 9.0 sphere tessellation (Debian libglu1-mesa 9.0.2; facts, for an identical Rust mesh):
 *   theta_i = 2*pi*i/slices (i = 0..slices, i = slices reuses i = 0), phi_j = pi*j/stacks (j = 0..stacks);
 *   angles computed as float, sin/cos in double, results stored as float.
 *   P(i,j) = r*(sin phi_j * sin theta_i, sin phi_j * cos theta_i, cos phi_j)   <- x uses SIN(theta), y COS(theta)
 *   N(i,j) = (sin phi_j * sin theta_i, sin phi_j * cos theta_i, cos phi_j); sin phi_0 = sin phi_stacks = 0 exactly
 *   for positions.
 *   1. top cap: GL_TRIANGLE_FAN: normal (0,0,1), vertex (0,0,r); then for i = slices down to 0: N(i,1), P(i,1).
 *   2. bottom cap: GL_TRIANGLE_FAN: normal ~(0,0,-1) (GLU computes it from the stack cache; x,y ~1e-16),
 *      vertex (0,0,-r); then for i = 0..slices: N(i,stacks-1), P(i,stacks-1).
 *   3. for j = 1 .. stacks-2: GL_QUAD_STRIP: for i = 0..slices: N(i,j+1), P(i,j+1), N(i,j), P(i,j).
 *   Pole axis is object z, i.e. the sphere's poles point at / away from the eye. */
#include "../common.h"

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 128, 128);
    glClearColor(0, 0, 0, 1);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(30.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    GLfloat la[] = {0, 0, 0, 1}, ld[] = {1, 1, 1, 1}, ls[] = {1, 1, 1, 1}, lp[] = {1, 1, 2, 0};
    glLightfv(GL_LIGHT0, GL_AMBIENT, la);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, ld);
    glLightfv(GL_LIGHT0, GL_SPECULAR, ls);
    glLightfv(GL_LIGHT0, GL_POSITION, lp);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    GLfloat ma[] = {0.1f, 0.1f, 0.1f, 1}, md[] = {0.8f, 0.3f, 0.2f, 1}, ms[] = {0.9f, 0.9f, 0.9f, 1},
            me[] = {0, 0, 0, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ma);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, md);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, ms);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, me);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40);
    glTranslatef(0, 0, -4);
    GLUquadric *q = gluNewQuadric();
    gluSphere(q, 1.0, 32, 24);
    gluDeleteQuadric(q);
    finish_and_write(conf_outdir, "lit_sphere");
    return 0;
}
