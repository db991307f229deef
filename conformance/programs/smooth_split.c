/* smooth_split.c — smooth shading of quads, quad strips and polygons with distinct vertex colours: pins how the
 * implementation splits them into triangles (the diagonal shows), plus smooth lines and triangles.
 * 256x128 image, 4x2 tiles of 64x64, glOrtho(0,64,0,64,-1,1), lighting off, glShadeModel(GL_SMOOTH).
 * Tiles: 0 one GL_QUADS quad (0,0)-(62,0)-(62,62)-(0,62) colours red, green, blue, white; 1 same quad with vertex
 * order rotated by one; 2 GL_QUAD_STRIP of 3 quads, colours alternate; 3 GL_POLYGON hexagon, 6 colours;
 * 4 GL_POLYGON pentagon non-symmetric; 5 a GL_TRIANGLE_FAN with the same hexagon (for comparison); 6 smooth
 * GL_LINES/LINE_STRIP with colour ramps; 7 a lit smooth quad (LIGHT0 positional (32,32,20,1), normals tilted per
 * vertex, material diffuse 0.9) — the lit colours are per vertex, interpolation pins the diagonal too. */
#include "../common.h"

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 256, 128);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 64, 0, 64, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    static const float q[4][2] = {{1.2f, 1.3f}, {62.4f, 1.1f}, {62.2f, 62.6f}, {1.1f, 62.3f}};
    static const float c[6][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}, {1, 1, 0}, {0, 1, 1}};

    conf_tile(0, 0, 4, 2);
    glBegin(GL_QUADS);
    for (int k = 0; k < 4; k++) { glColor3fv(c[k]); glVertex2fv(q[k]); }
    glEnd();

    conf_tile(1, 0, 4, 2);
    glBegin(GL_QUADS);
    for (int k = 0; k < 4; k++) { glColor3fv(c[k]); glVertex2fv(q[(k + 1) % 4]); }
    glEnd();

    conf_tile(2, 0, 4, 2);
    glBegin(GL_QUAD_STRIP);
    for (int k = 0; k < 8; k++) {
        glColor3fv(c[(k * 5) % 6]);
        glVertex2f(1.3f + 20.4f * (k / 2), (k & 1) ? 62.2f : 1.4f);
    }
    glEnd();

    static const float hex[6][2] = {{32.2f, 1.3f}, {61.1f, 17.2f}, {61.3f, 47.1f}, {32.1f, 62.4f}, {2.3f, 47.2f}, {2.1f, 17.3f}};
    conf_tile(3, 0, 4, 2);
    glBegin(GL_POLYGON);
    for (int k = 0; k < 6; k++) { glColor3fv(c[k]); glVertex2fv(hex[k]); }
    glEnd();

    conf_tile(0, 1, 4, 2);
    glBegin(GL_POLYGON);
    glColor3f(1, 0, 0); glVertex2f(5.2f, 3.1f);
    glColor3f(0, 1, 0); glVertex2f(58.3f, 9.4f);
    glColor3f(0, 0, 1); glVertex2f(60.1f, 44.2f);
    glColor3f(1, 1, 1); glVertex2f(25.3f, 61.2f);
    glColor3f(0.2f, 0.2f, 0.2f); glVertex2f(3.3f, 38.1f);
    glEnd();

    conf_tile(1, 1, 4, 2);
    glBegin(GL_TRIANGLE_FAN);
    for (int k = 0; k < 6; k++) { glColor3fv(c[k]); glVertex2fv(hex[k]); }
    glEnd();

    conf_tile(2, 1, 4, 2);
    glBegin(GL_LINES);
    for (int k = 0; k < 6; k++) {
        glColor3fv(c[k]); glVertex2f(2.5f, 4.5f + 10 * k);
        glColor3fv(c[(k + 2) % 6]); glVertex2f(61.5f, 8.5f + 9 * k);
    }
    glEnd();
    glBegin(GL_LINE_STRIP);
    for (int k = 0; k < 6; k++) { glColor3fv(c[k]); glVertex2f(4.5f + 11 * k, (k & 1) ? 58.5f : 40.5f); }
    glEnd();

    conf_tile(3, 1, 4, 2);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    GLfloat lp[] = {32, 32, 20, 1}, d[] = {0.9f, 0.9f, 0.9f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, lp);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, d);
    glBegin(GL_QUADS);
    glNormal3f(-0.6f, -0.6f, 0.53f); glVertex2fv(q[0]);
    glNormal3f(0.0f, 0.0f, 1.0f); glVertex2fv(q[1]);
    glNormal3f(0.6f, 0.6f, 0.53f); glVertex2fv(q[2]);
    glNormal3f(0.9f, -0.3f, 0.3f); glVertex2fv(q[3]);
    glEnd();
    finish_and_write(conf_outdir, "smooth_split");
    return 0;
}
