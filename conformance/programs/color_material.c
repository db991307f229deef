/* color_material.c — glColorMaterial in all 5 modes, per face, latching rules.
 * 256x192 image, 4x3 tiles of 64x64. Each tile: glOrtho(-1,1,-1,1,-10,10), LIGHT0 white diffuse+specular,
 * ambient (0.4,0.4,0.4,1), positional at (0.3,0.5,2,1); two-side ON; material front/back reset to defaults and
 * specular (0.5,0.5,0.5,1) shininess 16. Geometry: a 6x6 GL_QUADS grid over [-0.95,0.95]^2, CCW (front), with per-
 * vertex glColor4f(r=(x+1)/2, g=(y+1)/2, b=0.5, a=0.75) and normal (0,0,1); tiles 7, 8 and 10 draw the left half CCW
 * and the right half CW (seen from the back) with normal (0,0,-1).
 * Tiles: 0 EMISSION; 1 AMBIENT; 2 DIFFUSE; 3 SPECULAR; 4 AMBIENT_AND_DIFFUSE (all on FRONT_AND_BACK);
 * 5 COLOR_MATERIAL off (colour ignored); 6 DIFFUSE tracking of an out-of-range colour (1.5,-0.3,0.6,1.2), no
 * per-vertex colour (see quirk_colormat_latch.c for the enable-latch rules); 7 DIFFUSE on FRONT only; 8 DIFFUSE on BACK only with two-sided lighting OFF (back faces show
 * the front colour, untouched by the tracking; the two-sided BACK-only case is quirk_colormat_back.c, a Mesa bug); 9 glColorMaterial(FRONT, EMISSION) called
 * while enabled after glColor (immediate copy), then geometry without glColor; 10 AMBIENT_AND_DIFFUSE FRONT_AND_BACK
 * with half CW; 11 glMaterial(DIFFUSE) while tracking DIFFUSE is on (the call is overridden by the next glColor).
 * color_material.txt: material values and COLOR_MATERIAL_FACE/PARAMETER after each tile. */
#include "../common.h"

static void reset_material(void)
{
    GLfloat a[] = {0.2f, 0.2f, 0.2f, 1}, d[] = {0.8f, 0.8f, 0.8f, 1}, z[] = {0, 0, 0, 1}, s[] = {0.5f, 0.5f, 0.5f, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, a);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, d);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, s);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, z);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 16);
}

static void grid(int with_colour, int half_cw)
{
    const int n = 6;
    glNormal3f(0, 0, 1);
    glBegin(GL_QUADS);
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            float x[4], y[4];
            float xa = -0.95f + 1.9f * i / n, xb = -0.95f + 1.9f * (i + 1) / n;
            float ya = -0.95f + 1.9f * j / n, yb = -0.95f + 1.9f * (j + 1) / n;
            x[0] = xa; y[0] = ya; x[1] = xb; y[1] = ya; x[2] = xb; y[2] = yb; x[3] = xa; y[3] = yb;
            int cw = half_cw && i >= n / 2;
            glNormal3f(0, 0, cw ? -1.0f : 1.0f);
            for (int k = 0; k < 4; k++) {
                int kk = cw ? (4 - k) % 4 : k;
                if (with_colour) glColor4f((x[kk] + 1) / 2, (y[kk] + 1) / 2, 0.5f, 0.75f);
                glVertex2f(x[kk], y[kk]);
            }
        }
    glEnd();
}

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 256, 192);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    GLfloat la[] = {0.2f, 0.2f, 0.2f, 1}, lp[] = {0.3f, 0.5f, 2, 1};
    GLfloat ld[] = {0.6f, 0.6f, 0.6f, 1}, ls[] = {0.4f, 0.4f, 0.4f, 1};
    glLightfv(GL_LIGHT0, GL_AMBIENT, la);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, ld);
    glLightfv(GL_LIGHT0, GL_SPECULAR, ls);
    static const GLenum modes[] = {GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE};
    report_open("color_material");
    for (int t = 0; t < 12; t++) {
        conf_tile(t % 4, t / 4, 4, 3);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(-1, 1, -1, 1, -10, 10);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glLightfv(GL_LIGHT0, GL_POSITION, lp);
        glDisable(GL_COLOR_MATERIAL);
        glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
        glColor4f(1, 1, 1, 1);
        reset_material();
        int colour = 1, half = 0;
        if (t < 5) {
            glColorMaterial(GL_FRONT_AND_BACK, modes[t]);
            glEnable(GL_COLOR_MATERIAL);
        } else if (t == 6) {
            glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
            glEnable(GL_COLOR_MATERIAL);
            glColor4f(1.5f, -0.3f, 0.6f, 1.2f);   /* out-of-range current colour: not clamped on input? */
            colour = 0;
        } else if (t == 7 || t == 8) {
            glColorMaterial(t == 7 ? GL_FRONT : GL_BACK, GL_DIFFUSE);
            glEnable(GL_COLOR_MATERIAL);
            if (t == 8) glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
            half = 1;
        } else if (t == 9) {
            glColorMaterial(GL_FRONT, GL_DIFFUSE);
            glEnable(GL_COLOR_MATERIAL);
            glColor3f(0.1f, 0.3f, 0.7f);
            glColorMaterial(GL_FRONT, GL_EMISSION);
            colour = 0;
        } else if (t == 10) {
            glEnable(GL_COLOR_MATERIAL);
            half = 1;
        } else if (t == 11) {
            glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
            glEnable(GL_COLOR_MATERIAL);
            GLfloat d[] = {0.0f, 0.0f, 1.0f, 1};
            glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, d);
        }
        if (t == 11) {
            /* first quad row without colour (uses the glMaterial value), then coloured rows */
            glNormal3f(0, 0, 1);
            glBegin(GL_QUADS);
            glVertex2f(-0.95f, -0.95f); glVertex2f(0.95f, -0.95f); glVertex2f(0.95f, -0.3f); glVertex2f(-0.95f, -0.3f);
            glColor3f(0.9f, 0.5f, 0.1f);
            glVertex2f(-0.95f, 0.3f); glVertex2f(0.95f, 0.3f); glVertex2f(0.95f, 0.95f); glVertex2f(-0.95f, 0.95f);
            glEnd();
        } else {
            grid(colour, half);
        }
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
        char key[96];
        GLfloat v[4];
        GLint iv[2];
        static const char *pnn[] = {"EMISSION", "AMBIENT", "DIFFUSE", "SPECULAR"};
        for (int f = 0; f < 2; f++)
            for (int p = 0; p < 4; p++) {
                snprintf(key, sizeof key, "tile%d %s %s", t, f ? "BACK" : "FRONT", pnn[p]);
                glGetMaterialfv(f ? GL_BACK : GL_FRONT, modes[p], v);
                report_f(key, v, 4);
            }
        snprintf(key, sizeof key, "tile%d COLOR_MATERIAL_FACE PARAMETER", t);
        glGetIntegerv(GL_COLOR_MATERIAL_FACE, iv);
        glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, iv + 1);
        report(key, "0x%04x 0x%04x", iv[0], iv[1]);
        snprintf(key, sizeof key, "tile%d CURRENT_COLOR", t);
        glGetFloatv(GL_CURRENT_COLOR, v);
        report_f(key, v, 4);
    }
    report_errors_drain("errors at end");
    finish_and_write(conf_outdir, "color_material");
    return 0;
}
