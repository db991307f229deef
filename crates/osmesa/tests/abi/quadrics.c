/* tests/abi/quadrics.c — an unmodified OSMesa + GLU program: lit GLU quadrics (SMOOTH and FLAT normals),
 * gluPerspective / gluLookAt / gluOrtho2D, glRect. Writes the raw RGBA buffer (bottom-up) to stdout.
 * The ABI test runs it on Mesa and on glimmer and compares the bytes. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

#define W 160
#define H 120

int main(void)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char *buf = calloc(W * H, 4);
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H))
        return 1;
    glDisable(GL_DITHER);
    glClearColor(0.1f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    GLfloat pos[4] = {1.0f, 2.0f, 3.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)W / H, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.0, 8.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    GLUquadric *q = gluNewQuadric();
    GLfloat red[4] = {0.8f, 0.2f, 0.2f, 1.0f}, green[4] = {0.2f, 0.8f, 0.3f, 1.0f};
    GLfloat blue[4] = {0.2f, 0.3f, 0.9f, 1.0f}, white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);

    glPushMatrix();
    glTranslatef(-1.6f, 0.8f, 0.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    gluQuadricNormals(q, GLU_SMOOTH);
    gluSphere(q, 1.0, 24, 16);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.6f, 0.2f, 0.0f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, green);
    gluQuadricNormals(q, GLU_FLAT);
    gluCylinder(q, 0.8, 0.3, 1.5, 16, 3);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-1.2f, -1.5f, 0.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
    gluQuadricNormals(q, GLU_SMOOTH);
    gluDisk(q, 0.3, 0.9, 20, 2);
    glTranslatef(2.4f, 0.0f, 0.0f);
    gluQuadricNormals(q, GLU_FLAT);
    gluPartialDisk(q, 0.2, 0.9, 20, 2, 30.0, 240.0);
    glPopMatrix();
    gluDeleteQuadric(q);

    /* A 2D overlay with gluOrtho2D and glRect. */
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, W, 0.0, H);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3ub(250, 200, 40);
    glRecti(4, 4, 20, 12);

    glFinish();
    if (glGetError() != GL_NO_ERROR)
        return 2;
    fwrite(buf, 4, W * H, stdout);
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
