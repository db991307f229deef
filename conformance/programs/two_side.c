/* two_side.c — two-sided lighting with CCW and CW front faces, and facing from the window-space area sign.
 * 256x128 image, 4x2 tiles of 64x64. Perspective gluPerspective(50,1,1,10), gluLookAt(0,1.2,3, 0,0,0, 0,1,0).
 * Object: gluCylinder(0.8, 0.8, 1.2, 24, 4) GLU_SMOOTH, rotated -90 about x (axis up), open so its inside (back faces
 * with CCW) is visible. LIGHT0 white at (1,2,3,0) (eye space). Front material diffuse (0.9,0.3,0.1), back (0.1,0.4,0.9);
 * specular white, shininess 20 on both faces.
 * Tiles (row 0): 0 two-side off, CCW; 1 two-side on, CCW; 2 two-side on, glFrontFace(CW); 3 two-side off, CW.
 * Row 1: explicit triangles in ortho (-1,1): each tile draws, in its lower half, a CCW (left) and a CW (right)
 * triangle with normal (0,0,1), and in its upper half the same pair with normal (0,0,-1):
 * 4 two-side on CCW; 5 two-side on CW; 6 two-side on, CULL_FACE BACK; 7 two-side on, LIGHT_MODEL_LOCAL_VIEWER and
 * a degenerate (zero-area) triangle plus a line of triangles with tiny areas. */
#include "../common.h"

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 256, 128);
    glClearColor(0.05f, 0.05f, 0.05f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    GLfloat fd[] = {0.9f, 0.3f, 0.1f, 1}, bd[] = {0.1f, 0.4f, 0.9f, 1}, s[] = {1, 1, 1, 1};
    glMaterialfv(GL_FRONT, GL_DIFFUSE, fd);
    glMaterialfv(GL_BACK, GL_DIFFUSE, bd);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, s);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);
    GLUquadric *q = gluNewQuadric();
    gluQuadricNormals(q, GLU_SMOOTH);
    report_open("two_side");
    for (int t = 0; t < 8; t++) {
        conf_tile(t % 4, t / 4, 4, 2);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        GLfloat lp[] = {1, 2, 3, 0};
        glLightfv(GL_LIGHT0, GL_POSITION, lp);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, t == 0 || t == 3 ? GL_FALSE : GL_TRUE);
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, t == 7);
        glFrontFace(t == 2 || t == 3 || t == 5 ? GL_CW : GL_CCW);
        if (t == 6) glEnable(GL_CULL_FACE); else glDisable(GL_CULL_FACE);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        if (t < 4) {
            gluPerspective(50, 1, 1, 10);
            glMatrixMode(GL_MODELVIEW);
            gluLookAt(0, 1.2, 3, 0, 0, 0, 0, 1, 0);
            glRotatef(-90, 1, 0, 0);
            glTranslatef(0, 0, -0.6f);
            gluCylinder(q, 0.8, 0.8, 1.2, 24, 4);
        } else {
            glOrtho(-1, 1, -1, 1, -1, 1);
            glMatrixMode(GL_MODELVIEW);
            glBegin(GL_TRIANGLES);
            for (int h = 0; h < 2; h++) {
                float y0 = h ? 0.05f : -0.9f, y1 = y0 + 0.6f;
                glNormal3f(0, 0, h ? -1.0f : 1.0f);
                glVertex2f(-0.9f, y0); glVertex2f(-0.1f, y0); glVertex2f(-0.5f, y1);   /* CCW */
                glVertex2f(0.1f, y0); glVertex2f(0.5f, y1); glVertex2f(0.9f, y0);      /* CW */
            }
            glNormal3f(0, 0, 1);
            if (t == 7) {
                glVertex2f(-0.9f, 0.8f); glVertex2f(0.0f, 0.8f); glVertex2f(0.9f, 0.8f);  /* zero area */
                glVertex2f(-0.9f, 0.7f); glVertex2f(0.9f, 0.7f); glVertex2f(0.9f, 0.72f); /* thin CCW */
                glVertex2f(-0.9f, 0.95f); glVertex2f(0.9f, 0.97f); glVertex2f(0.9f, 0.95f); /* thin CW */
            }
            glEnd();
        }
        GLint ff;
        glGetIntegerv(GL_FRONT_FACE, &ff);
        char key[64];
        snprintf(key, sizeof key, "tile%d FRONT_FACE", t);
        report(key, "0x%04x", ff);
    }
    gluDeleteQuadric(q);
    report_errors_drain("errors at end");
    finish_and_write(conf_outdir, "two_side");
    return 0;
}
