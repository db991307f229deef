/* scenes/emissive_night.c — emissive surfaces with LIGHTING enabled and no light enabled.
 *
 * Output: <outdir>/emissive_night.ppm (+ .pam: alpha = material diffuse alpha), 128x96, rows top-down.
 * Context: OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL), RGBA8 128x96, GL_DITHER disabled.
 * State, in call order:
 *   glViewport(0, 0, 128, 96); glClearColor(0, 0, 0.05, 1); glClear(COLOR | DEPTH); glEnable(GL_DEPTH_TEST)
 *   PROJECTION = glOrtho(-4, 4, -3, 3, -5, 5); MODELVIEW identity except the per-object glTranslatef below
 *   glEnable(GL_LIGHTING); NO glEnable(GL_LIGHTi); LIGHT_MODEL_AMBIENT default (0.2,0.2,0.2,1)
 *   So colour = emission + material_ambient * (0.2,0.2,0.2), alpha = material diffuse alpha.
 *   Objects (material set on GL_FRONT_AND_BACK before each; unspecified parameters keep the previous value,
 *   starting from the GL defaults: ambient (0.2,0.2,0.2,1), diffuse (0.8,0.8,0.8,1)):
 *   1. translate (-2.5, 1, 0): EMISSION (0.9,0.1,0.1,1), AMBIENT (0.5,0.5,0.5,1): gluSphere(q, 1.0, 20, 14)
 *   2. translate ( 0.0, 1, 0): EMISSION (0.1,0.8,0.2,1), AMBIENT (1,0,1,1): gluSphere(q, 1.0, 20, 14)
 *   3. translate ( 2.5, 1, 0): EMISSION (0.2,0.3,0.9,1), AMBIENT (0,0,0,1), SPECULAR (1,1,1,1) shininess 50
 *      (specular has no effect without lights): gluSphere(q, 1.0, 20, 14)
 *   4. translate (0, -1.8, 0): EMISSION (0.6,0.5,0.0,1), AMBIENT (0.2,0.2,0.2,1), DIFFUSE (0.8,0.8,0.8,0.5):
 *      GL_QUADS quad normal (0,0,1): (-3.5,-0.8,0) (3.5,-0.8,0) (3.5,0.8,0) (-3.5,0.8,0)
 *   gluSphere tessellation: see lit_sphere.c. */
#include "../common.h"

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 128, 96);
    glClearColor(0, 0, 0.05f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-4, 4, -3, 3, -5, 5);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_LIGHTING);
    GLUquadric *q = gluNewQuadric();

    GLfloat e1[] = {0.9f, 0.1f, 0.1f, 1}, a1[] = {0.5f, 0.5f, 0.5f, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, e1);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, a1);
    glLoadIdentity(); glTranslatef(-2.5f, 1, 0); gluSphere(q, 1.0, 20, 14);

    GLfloat e2[] = {0.1f, 0.8f, 0.2f, 1}, a2[] = {1, 0, 1, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, e2);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, a2);
    glLoadIdentity(); glTranslatef(0, 1, 0); gluSphere(q, 1.0, 20, 14);

    GLfloat e3[] = {0.2f, 0.3f, 0.9f, 1}, a3[] = {0, 0, 0, 1}, s3[] = {1, 1, 1, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, e3);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, a3);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, s3);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 50);
    glLoadIdentity(); glTranslatef(2.5f, 1, 0); gluSphere(q, 1.0, 20, 14);

    GLfloat e4[] = {0.6f, 0.5f, 0.0f, 1}, a4[] = {0.2f, 0.2f, 0.2f, 1}, d4[] = {0.8f, 0.8f, 0.8f, 0.5f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, e4);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, a4);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, d4);
    glLoadIdentity(); glTranslatef(0, -1.8f, 0);
    glNormal3f(0, 0, 1);
    glBegin(GL_QUADS);
    glVertex3f(-3.5f, -0.8f, 0); glVertex3f(3.5f, -0.8f, 0); glVertex3f(3.5f, 0.8f, 0); glVertex3f(-3.5f, 0.8f, 0);
    glEnd();
    gluDeleteQuadric(q);
    finish_and_write(conf_outdir, "emissive_night");
    return 0;
}
