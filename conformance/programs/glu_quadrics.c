/* glu_quadrics.c — GLU quadrics (gluCylinder, gluDisk, gluPartialDisk, gluSphere) with GLU_FLAT and GLU_SMOOTH
 * normals, and the GLU matrix helpers gluLookAt / gluPerspective / gluOrtho2D.
 * Image quadrics, 256x128 = 4x2 tiles of 64x64: gluPerspective(45, 1, 1, 20), gluLookAt(2.5,2,3.5, 0,0,0, 0,1,0),
 * LIGHT0 white at (2,3,4,1) set after the lookAt; material diffuse (0.7,0.6,0.3), specular (0.5) shininess 30.
 * Row 0 GLU_SMOOTH, row 1 GLU_FLAT: cylinder (0.8, 0.4, 1.4, 16, 3) rotated -90 about x; disk (0.3, 1.0, 20, 3);
 * partial disk (0.2, 1.0, 20, 2, 30, 240); sphere (0.9, 12, 8) (row 1 also glShadeModel(GL_FLAT)).
 * Image ortho2d, 128x128: gluOrtho2D(0, 10, 0, 10), unlit coloured quads and a GLU_LINE disk and GLU_POINT sphere
 * (style variations), gluQuadricOrientation(GLU_INSIDE) cylinder with lighting on.
 * glu_quadrics.txt: the projection and modelview matrices produced by gluPerspective / gluLookAt / gluOrtho2D. */
#include "../common.h"

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 256, 128);
    glClearColor(0.1f, 0.12f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    GLfloat d[] = {0.7f, 0.6f, 0.3f, 1}, s[] = {0.5f, 0.5f, 0.5f, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, d);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, s);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30);
    report_open("glu_quadrics");
    GLUquadric *q = gluNewQuadric();
    for (int t = 0; t < 8; t++) {
        conf_tile(t % 4, t / 4, 4, 2);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(45, 1, 1, 20);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        gluLookAt(2.5, 2, 3.5, 0, 0, 0, 0, 1, 0);
        if (t == 0) {
            GLfloat m[16];
            glGetFloatv(GL_PROJECTION_MATRIX, m); report_f("gluPerspective(45,1,1,20)", m, 16);
            glGetFloatv(GL_MODELVIEW_MATRIX, m); report_f("gluLookAt(2.5,2,3.5, 0,0,0, 0,1,0)", m, 16);
        }
        GLfloat lp[] = {2, 3, 4, 1};
        glLightfv(GL_LIGHT0, GL_POSITION, lp);
        gluQuadricNormals(q, t < 4 ? GLU_SMOOTH : GLU_FLAT);
        glShadeModel(t < 4 ? GL_SMOOTH : GL_FLAT);
        switch (t % 4) {
        case 0: glRotatef(-90, 1, 0, 0); glTranslatef(0, 0, -0.7f); gluCylinder(q, 0.8, 0.4, 1.4, 16, 3); break;
        case 1: gluDisk(q, 0.3, 1.0, 20, 3); break;
        case 2: gluPartialDisk(q, 0.2, 1.0, 20, 2, 30, 240); break;
        case 3: gluSphere(q, 0.9, 12, 8); break;
        }
    }
    glShadeModel(GL_SMOOTH);
    finish_and_write(conf_outdir, "quadrics");

    OSMesaContext c2 = conf_create_context();
    conf_make_current(c2, 128, 128);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    gluOrtho2D(0, 10, 0, 10);
    {
        GLfloat m[16];
        glGetFloatv(GL_PROJECTION_MATRIX, m); report_f("gluOrtho2D(0,10,0,10)", m, 16);
    }
    glMatrixMode(GL_MODELVIEW);
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0); glVertex2f(0.5f, 0.5f); glColor3f(0, 1, 0); glVertex2f(4.5f, 0.5f);
    glColor3f(0, 0, 1); glVertex2f(4.5f, 4.5f); glColor3f(1, 1, 0); glVertex2f(0.5f, 4.5f);
    glEnd();
    GLUquadric *q2 = gluNewQuadric();
    glColor3f(0.8f, 0.8f, 1);
    gluQuadricDrawStyle(q2, GLU_LINE);
    glPushMatrix(); glTranslatef(7.5f, 2.5f, 0); gluDisk(q2, 0.5, 2, 12, 2); glPopMatrix();
    gluQuadricDrawStyle(q2, GLU_POINT);
    glPushMatrix(); glTranslatef(2.5f, 7.5f, 0); gluSphere(q2, 2, 10, 6); glPopMatrix();
    gluQuadricDrawStyle(q2, GLU_FILL);
    gluQuadricOrientation(q2, GLU_INSIDE);
    gluQuadricNormals(q2, GLU_SMOOTH);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glPushMatrix(); glTranslatef(7.5f, 7.5f, 0); glRotatef(60, 1, 0, 0); glScalef(1, 1, 1);
    gluCylinder(q2, 2, 2, 1.0, 16, 2); glPopMatrix();
    finish_and_write(conf_outdir, "ortho2d");
    gluDeleteQuadric(q);
    gluDeleteQuadric(q2);
    report_errors_drain("errors at end");
    return 0;
}
