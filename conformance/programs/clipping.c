/* clipping.c — lit, smooth and flat primitives clipped against the perspective frustum planes.
 * 256x256 image, 2x2 tiles of 128x128. Projection gluPerspective(60, 1, 1, 5); modelview identity (eye at origin
 * looking down -z). LIGHT0 white positional at (0,2,0,1), LIGHT1 diffuse (0.3,0.3,0.8) directional (-1,0,1,0).
 * Material ambient (0.2), diffuse (0.8,0.7,0.5), specular (0.6,0.6,0.6) shininess 12.
 * Tile 0: a big triangle from z=-0.3 (in front of near) to z=-4 crossing the near plane and both sides;
 * Tile 1: a quad strip running from z=-2 to z=-8 (crossing the far plane), per-vertex normals tilting;
 * Tile 2: glShadeModel(GL_FLAT): triangles and a polygon crossing the left/right/top/bottom planes; the provoking
 *   vertex is outside the frustum for some (the colour must still be the provoking vertex's);
 * Tile 3: lighting off, smooth colours, a triangle with one vertex behind the eye (z=+1, w<0 after projection),
 *   lines crossing near and side planes, points outside (must not appear). */
#include "../common.h"

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 256, 256);
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    gluPerspective(60, 1, 1, 5);
    glMatrixMode(GL_MODELVIEW);
    GLfloat lp0[] = {0, 2, 0, 1}, lp1[] = {-1, 0, 1, 0}, ld1[] = {0.3f, 0.3f, 0.8f, 1};
    GLfloat md[] = {0.8f, 0.7f, 0.5f, 1}, ms[] = {0.6f, 0.6f, 0.6f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, lp0);
    glLightfv(GL_LIGHT1, GL_POSITION, lp1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, ld1);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, md);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, ms);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 12);
    glEnable(GL_LIGHTING);

    conf_tile(0, 0, 2, 2);
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0.3f, 0.95f); glVertex3f(-0.2f, -0.25f, -0.3f);
    glNormal3f(0.5f, 0.5f, 0.7f); glVertex3f(4.0f, -1.0f, -4.0f);
    glNormal3f(-0.5f, 0.2f, 0.8f); glVertex3f(-3.0f, 2.5f, -3.5f);
    glEnd();

    conf_tile(1, 0, 2, 2);
    glBegin(GL_QUAD_STRIP);
    for (int k = 0; k <= 6; k++) {
        float z = -2.0f - k, nt = 0.15f * k;
        glNormal3f(nt, 1, 0.2f); glVertex3f(-1.2f, -0.8f, z);
        glNormal3f(-nt, 1, 0.2f); glVertex3f(1.2f, -0.8f, z);
    }
    glEnd();

    conf_tile(0, 1, 2, 2);
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0, 1); glVertex3f(-1.5f, -0.5f, -2);
    glNormal3f(0, 1, 1); glVertex3f(0.0f, 0.5f, -2);
    glNormal3f(1, 0, 0.2f); glVertex3f(-3.0f, 0.8f, -2);          /* provoking, outside left */
    glNormal3f(0, 0, 1); glVertex3f(0.5f, -3.0f, -2.5f);          /* crossing bottom */
    glNormal3f(-1, 0, 0.3f); glVertex3f(1.5f, 0.2f, -2.5f);
    glNormal3f(0, 1, 0.1f); glVertex3f(1.0f, -0.3f, -2.5f);
    glEnd();
    glBegin(GL_POLYGON);                                           /* provoking = first vertex, outside top */
    glNormal3f(0.3f, 0.3f, 1); glVertex3f(0.2f, 3.0f, -3);
    glNormal3f(0, 0, 1); glVertex3f(-0.8f, 0.9f, -3);
    glNormal3f(1, 0, 0); glVertex3f(0.4f, 0.7f, -3);
    glNormal3f(0, 1, 0); glVertex3f(3.5f, 1.5f, -3);
    glEnd();
    glShadeModel(GL_SMOOTH);

    conf_tile(1, 1, 2, 2);
    glDisable(GL_LIGHTING);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(-0.5f, -0.5f, -2);
    glColor3f(0, 1, 0); glVertex3f(0.6f, -0.4f, -2);
    glColor3f(0, 0, 1); glVertex3f(0.0f, 0.3f, 1.0f);              /* behind the eye */
    glEnd();
    glBegin(GL_LINES);
    glColor3f(1, 1, 0); glVertex3f(-0.9f, 0.6f, -1.5f);
    glColor3f(0, 1, 1); glVertex3f(-0.2f, 0.5f, -0.2f);           /* crosses near */
    glColor3f(1, 0, 1); glVertex3f(-3.0f, -0.2f, -2);
    glColor3f(1, 1, 1); glVertex3f(0.5f, 0.8f, -2);               /* crosses left */
    glEnd();
    glBegin(GL_POINTS);
    glColor3f(1, 1, 1);
    glVertex3f(0, 0, -0.5f); glVertex3f(0, 0, -6); glVertex3f(5, 0, -2); glVertex3f(0.2f, 0.2f, -2);
    glEnd();
    finish_and_write(conf_outdir, "clipping");
    return 0;
}
