/* normals.c — GL_NORMALIZE and GL_RESCALE_NORMAL under scaled modelviews, and non-unit input normals.
 * 256x192 image, 4x3 tiles of 64x64. glOrtho(-1.2,1.2,-1.2,1.2,-10,10). LIGHT0 white, directional (0.4,0.6,1,0)
 * (set with identity modelview), material specular (0.7,0.7,0.7) shininess 25.
 * Row 0: gluSphere(0.5, 24, 16) drawn under glScalef(2,2,2): 0 neither, 1 NORMALIZE, 2 RESCALE_NORMAL, 3 both.
 * Row 1: gluSphere(1, 24, 16) under glScalef(1, 0.5, 1) (non-uniform): 4 neither, 5 NORMALIZE, 6 RESCALE_NORMAL, 7 both.
 * Row 2: a 8x8 quad grid [-1,1]^2 with normals of length 2.5 tilted per column, identity modelview:
 * 8 neither, 9 NORMALIZE, 10 RESCALE_NORMAL (no effect: identity), 11 NORMALIZE under glScalef(1,1,0.25). */
#include "../common.h"

static void grid_tilted(void)
{
    const int n = 8;
    glBegin(GL_QUADS);
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            float xa = -1 + 2.0f * i / n, xb = -1 + 2.0f * (i + 1) / n;
            float ya = -1 + 2.0f * j / n, yb = -1 + 2.0f * (j + 1) / n;
            float xs[4] = {xa, xb, xb, xa}, ys[4] = {ya, ya, yb, yb};
            for (int k = 0; k < 4; k++) {
                float nx = xs[k] * 0.8f, ny = ys[k] * 0.5f, nz = 1;
                float l = sqrtf(nx * nx + ny * ny + nz * nz) / 2.5f;
                glNormal3f(nx / l, ny / l, nz / l);
                glVertex2f(xs[k], ys[k]);
            }
        }
    glEnd();
}

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 256, 192);
    glClearColor(0.1f, 0.1f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    GLfloat lp[] = {0.4f, 0.6f, 1, 0}, s[] = {0.7f, 0.7f, 0.7f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, lp);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, s);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 25);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1.2, 1.2, -1.2, 1.2, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    for (int t = 0; t < 12; t++) {
        conf_tile(t % 4, t / 4, 4, 3);
        int mode = t % 4;
        if (t >= 8) mode = (t == 9 || t == 11) ? 1 : (t == 10 ? 2 : 0);
        if (mode & 1) glEnable(GL_NORMALIZE); else glDisable(GL_NORMALIZE);
        if (mode & 2) glEnable(GL_RESCALE_NORMAL); else glDisable(GL_RESCALE_NORMAL);
        glLoadIdentity();
        if (t < 4) { glScalef(2, 2, 2); conf_sphere(0.5, 24, 16); }
        else if (t < 8) { glScalef(1, 0.5f, 1); conf_sphere(1.0, 24, 16); }
        else { if (t == 11) glScalef(1, 1, 0.25f); grid_tilted(); }
    }
    report_open("normals");
    GLboolean b[2] = {glIsEnabled(GL_NORMALIZE), glIsEnabled(GL_RESCALE_NORMAL)};
    report_b("NORMALIZE RESCALE_NORMAL at end", b, 2);
    report_errors_drain("errors at end");
    finish_and_write(conf_outdir, "normals");
    return 0;
}
