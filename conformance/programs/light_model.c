/* light_model.c — glLightModel parameters.
 * 256x128 image, 4x2 tiles of 64x64. Perspective: gluPerspective(40, 1, 1, 10), gluLookAt(0,0,4, 0,0,0, 0,1,0),
 * gluSphere(1, 32, 20) GLU_SMOOTH at the origin (tiles 0-5); LIGHT0 white, position (1,1,2,0), set after the lookAt.
 * Material: ambient (0.3,0.3,0.3,1), diffuse (0.6,0.2,0.2,1), specular (0.9,0.9,0.9,1), shininess 30.
 * Tiles: 0 defaults; 1 LMA (0.6,0.3,0.0,1); 2 LMA 0; 3 LOCAL_VIEWER TRUE; 4 SEPARATE_SPECULAR_COLOR;
 * 5 SEPARATE_SPECULAR_COLOR + light ambient (-0.6,-0.6,-0.6) (primary clamps before the sum);
 * 6 two-side OFF and 7 two-side ON: a quad pair, the left one CCW (front), the right one CW (back) as seen,
 *   both normal (0,0,1); back material diffuse (0.1,0.3,0.9,1) ambient (0,0,0.3,1).
 * Writes light_model.txt with glGetFloatv/Integerv/Booleanv of the model state per tile. */
#include "../common.h"

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 256, 128);
    glClearColor(0.2f, 0.2f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    GLfloat ma[] = {0.3f, 0.3f, 0.3f, 1}, md[] = {0.6f, 0.2f, 0.2f, 1}, ms[] = {0.9f, 0.9f, 0.9f, 1};
    GLfloat ba[] = {0, 0, 0.3f, 1}, bd[] = {0.1f, 0.3f, 0.9f, 1};
    glMaterialfv(GL_FRONT, GL_AMBIENT, ma);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, md);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, ms);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30);
    glMaterialfv(GL_BACK, GL_AMBIENT, ba);
    glMaterialfv(GL_BACK, GL_DIFFUSE, bd);
    report_open("light_model");
    for (int t = 0; t < 8; t++) {
        conf_tile(t % 4, t / 4, 4, 2);
        GLfloat deflma[] = {0.2f, 0.2f, 0.2f, 1}, lamb[] = {0, 0, 0, 1};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, deflma);
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
        glLightfv(GL_LIGHT0, GL_AMBIENT, lamb);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(40, 1, 1, 10);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        gluLookAt(0, 0, 4, 0, 0, 0, 0, 1, 0);
        GLfloat lp[] = {1, 1, 2, 0};
        glLightfv(GL_LIGHT0, GL_POSITION, lp);
        switch (t) {
        case 1: { GLfloat a[] = {0.6f, 0.3f, 0.0f, 1}; glLightModelfv(GL_LIGHT_MODEL_AMBIENT, a); break; }
        case 2: { GLfloat a[] = {0, 0, 0, 1}; glLightModelfv(GL_LIGHT_MODEL_AMBIENT, a); break; }
        case 3: glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 1.0f); break;
        case 4: glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR); break;
        case 5: { GLfloat a[] = {-0.6f, -0.6f, -0.6f, 1};
            glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
            glLightfv(GL_LIGHT0, GL_AMBIENT, a); break; }
        case 7: glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 5); break;
        }
        char key[80];
        GLfloat v[4];
        GLint iv[4];
        GLboolean bv[4];
        snprintf(key, sizeof key, "tile%d LIGHT_MODEL_AMBIENT", t);
        glGetFloatv(GL_LIGHT_MODEL_AMBIENT, v); report_f(key, v, 4);
        snprintf(key, sizeof key, "tile%d LOCAL_VIEWER TWO_SIDE (bool)", t);
        glGetBooleanv(GL_LIGHT_MODEL_LOCAL_VIEWER, bv); glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE, bv + 1);
        report_b(key, bv, 2);
        snprintf(key, sizeof key, "tile%d COLOR_CONTROL (int)", t);
        glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, iv); report(key, "0x%04x", iv[0]);
        if (t < 6) {
            conf_sphere(1.0, 32, 20);
        } else {
            glNormal3f(0, 0, 1);
            glBegin(GL_QUADS); /* left: CCW */
            glVertex3f(-1.2f, -0.8f, 0); glVertex3f(-0.1f, -0.8f, 0); glVertex3f(-0.1f, 0.8f, 0); glVertex3f(-1.2f, 0.8f, 0);
            glEnd();
            glBegin(GL_QUADS); /* right: CW */
            glVertex3f(0.1f, -0.8f, 0); glVertex3f(0.1f, 0.8f, 0); glVertex3f(1.2f, 0.8f, 0); glVertex3f(1.2f, -0.8f, 0);
            glEnd();
        }
    }
    report_errors_drain("errors at end");
    finish_and_write(conf_outdir, "light_model");
    return 0;
}
