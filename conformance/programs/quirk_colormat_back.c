/* quirk_colormat_back.c — glColorMaterial(GL_BACK, GL_DIFFUSE) with two-sided lighting.
 * 64x64, glOrtho(-1,1,-1,1,-10,10), LIGHT0 ambient (0.2,0.2,0.2,1) diffuse (0.6,0.6,0.6,1) specular
 * (0.4,0.4,0.4,1) positional at (0.3,0.5,2,1), LIGHT_MODEL_TWO_SIDE TRUE, material specular (0.5,0.5,0.5,1)
 * shininess 16; a 6x6 GL_QUADS grid whose left half is CCW (front, normal +z) and right half CW (back,
 * normal -z), per-vertex colour (r=(x+1)/2, g=(y+1)/2, b=0.5, a=0.75).
 * §2.14.3: the back diffuse material tracks the colour, so back faces show the vertex colours lit by the
 * back material. Mesa 22.3.6 llvmpipe's generated vertex program computes only the red channel of the
 * back per-vertex light product (green and blue come out wrong). glimmer follows the spec (pinned by
 * crates/lighting/tests/terms.rs colour-material tests); listed in expected-differences.txt. */
#include "../common.h"

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 64, 64);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    GLfloat la[] = {0.2f, 0.2f, 0.2f, 1}, lp[] = {0.3f, 0.5f, 2, 1};
    GLfloat ld[] = {0.6f, 0.6f, 0.6f, 1}, ls[] = {0.4f, 0.4f, 0.4f, 1}, ms[] = {0.5f, 0.5f, 0.5f, 1};
    glLightfv(GL_LIGHT0, GL_AMBIENT, la);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, ld);
    glLightfv(GL_LIGHT0, GL_SPECULAR, ls);
    glLightfv(GL_LIGHT0, GL_POSITION, lp);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, ms);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 16);
    glColorMaterial(GL_BACK, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    const int n = 6;
    glBegin(GL_QUADS);
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            float x[4], y[4];
            float xa = -0.95f + 1.9f * i / n, xb = -0.95f + 1.9f * (i + 1) / n;
            float ya = -0.95f + 1.9f * j / n, yb = -0.95f + 1.9f * (j + 1) / n;
            x[0] = xa; y[0] = ya; x[1] = xb; y[1] = ya; x[2] = xb; y[2] = yb; x[3] = xa; y[3] = yb;
            int cw = i >= n / 2;
            glNormal3f(0, 0, cw ? -1.0f : 1.0f);
            for (int k = 0; k < 4; k++) {
                int kk = cw ? (4 - k) % 4 : k;
                glColor4f((x[kk] + 1) / 2, (y[kk] + 1) / 2, 0.5f, 0.75f);
                glVertex2f(x[kk], y[kk]);
            }
        }
    glEnd();
    finish_and_write(conf_outdir, "quirk_colormat_back");
    return 0;
}
