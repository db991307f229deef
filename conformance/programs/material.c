/* material.c — every glMaterial parameter and face.
 * 256x256 image, 4x4 tiles of 64x64. Tiles 0-11: glOrtho(-1.2,1.2,-1.2,1.2,-10,10), gluSphere(1,24,16) GLU_SMOOTH,
 * LIGHT0 white (ambient (0.3,0.3,0.3,1)) at (0.5,0.7,1,0); LMA default. Material reset to defaults per tile, then:
 * 0 defaults; 1 ambient (0.9,0.1,0.1,1); 2 diffuse (0.1,0.8,0.3,1); 3 specular (1,1,1,1) shininess 0 (0^0 region);
 * 4 specular shininess 5; 5 specular shininess 128; 6 emission (0.3,0.1,0.4,1); 7 AMBIENT_AND_DIFFUSE (0.8,0.6,0.1,1);
 * 8 diffuse alpha 0.5 (alpha channel in .pam); 9 glMateriali(SHININESS 64)+glMaterialiv(SPECULAR ints);
 * 10 material set only for GL_BACK (front stays default; two-side off so front is used);
 * 11 negative/over-range material values (diffuse (1.5,-0.5,0.7), emission (-0.2,0.1,0)).
 * Tiles 12-15: two-side ON, a CCW quad (left, front, normal (0,0,1)) and a CW quad (right, back, normal (0,0,-1)):
 * 12 FRONT material red, BACK blue; 13 FRONT_AND_BACK green; 14 only BACK set (orange);
 * 15 glMaterialfv inside glBegin/glEnd per vertex (allowed; changes diffuse per vertex).
 * material.txt: glGetMaterialfv/iv for FRONT and BACK after each tile. */
#include "../common.h"

static void reset_material(void)
{
    GLfloat a[] = {0.2f, 0.2f, 0.2f, 1}, d[] = {0.8f, 0.8f, 0.8f, 1}, z[] = {0, 0, 0, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, a);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, d);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, z);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, z);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0);
}

static void quads_pair(void)
{
    glBegin(GL_QUADS);
    glNormal3f(0, 0, 1);
    glVertex2f(-1.1f, -0.9f); glVertex2f(-0.1f, -0.9f); glVertex2f(-0.1f, 0.9f); glVertex2f(-1.1f, 0.9f);
    glNormal3f(0, 0, -1);  /* CW quad: the two-sided back normal -n points to the viewer */
    glVertex2f(0.1f, -0.9f); glVertex2f(0.1f, 0.9f); glVertex2f(1.1f, 0.9f); glVertex2f(1.1f, -0.9f);
    glEnd();
}

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 256, 256);
    glClearColor(0.1f, 0.1f, 0.1f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    GLfloat la[] = {0.3f, 0.3f, 0.3f, 1}, lp[] = {0.5f, 0.7f, 1, 0};
    glLightfv(GL_LIGHT0, GL_AMBIENT, la);
    report_open("material");
    static const GLenum pn[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION};
    static const char *pnn[] = {"AMBIENT", "DIFFUSE", "SPECULAR", "EMISSION"};
    for (int t = 0; t < 16; t++) {
        conf_tile(t % 4, t / 4, 4, 4);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(-1.2, 1.2, -1.2, 1.2, -10, 10);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glLightfv(GL_LIGHT0, GL_POSITION, lp);
        reset_material();
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, t >= 12);
        GLfloat w[] = {1, 1, 1, 1};
        switch (t) {
        case 1: { GLfloat a[] = {0.9f, 0.1f, 0.1f, 1}; glMaterialfv(GL_FRONT, GL_AMBIENT, a); break; }
        case 2: { GLfloat d[] = {0.1f, 0.8f, 0.3f, 1}; glMaterialfv(GL_FRONT, GL_DIFFUSE, d); break; }
        case 3: glMaterialfv(GL_FRONT, GL_SPECULAR, w); glMaterialf(GL_FRONT, GL_SHININESS, 0); break;
        case 4: glMaterialfv(GL_FRONT, GL_SPECULAR, w); glMaterialf(GL_FRONT, GL_SHININESS, 5); break;
        case 5: glMaterialfv(GL_FRONT, GL_SPECULAR, w); glMaterialf(GL_FRONT, GL_SHININESS, 128); break;
        case 6: { GLfloat e[] = {0.3f, 0.1f, 0.4f, 1}; glMaterialfv(GL_FRONT, GL_EMISSION, e); break; }
        case 7: { GLfloat c[] = {0.8f, 0.6f, 0.1f, 1}; glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, c); break; }
        case 8: { GLfloat d[] = {0.8f, 0.8f, 0.8f, 0.5f}; glMaterialfv(GL_FRONT, GL_DIFFUSE, d); break; }
        case 9: { GLint s[] = {0x7fffffff, 0x3fffffff, 0x1fffffff, 0x7fffffff};
            glMaterialiv(GL_FRONT, GL_SPECULAR, s); glMateriali(GL_FRONT, GL_SHININESS, 64); break; }
        case 10: { GLfloat d[] = {0.9f, 0.0f, 0.9f, 1}; glMaterialfv(GL_BACK, GL_DIFFUSE, d); break; }
        case 11: { GLfloat d[] = {1.5f, -0.5f, 0.7f, 1}, e[] = {-0.2f, 0.1f, 0, 1};
            glMaterialfv(GL_FRONT, GL_DIFFUSE, d); glMaterialfv(GL_FRONT, GL_EMISSION, e); break; }
        case 12: { GLfloat r[] = {0.9f, 0.1f, 0.1f, 1}, b[] = {0.1f, 0.1f, 0.9f, 1};
            glMaterialfv(GL_FRONT, GL_DIFFUSE, r); glMaterialfv(GL_BACK, GL_DIFFUSE, b); break; }
        case 13: { GLfloat g[] = {0.1f, 0.9f, 0.1f, 1}; glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, g); break; }
        case 14: { GLfloat o[] = {1.0f, 0.5f, 0.0f, 1}; glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, o); break; }
        }
        if (t < 12) {
            conf_sphere(1.0, 24, 16);
        } else if (t < 15) {
            quads_pair();
        } else {
            GLfloat c0[] = {1, 0, 0, 1}, c1[] = {0, 1, 0, 1}, c2[] = {0, 0, 1, 1}, c3[] = {1, 1, 0, 1};
            glNormal3f(0, 0, 1);
            glBegin(GL_TRIANGLES);
            glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, c0); glVertex2f(-1.1f, -1.0f);
            glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, c1); glVertex2f(1.0f, -1.0f);
            glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, c2); glVertex2f(-1.1f, 1.0f);
            glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, c3); glVertex2f(1.1f, 1.0f);  /* CW second triangle */
            glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, c0); glVertex2f(-0.9f, 1.1f);
            glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, c2); glVertex2f(1.1f, -0.9f);
            glEnd();
        }
        char key[96];
        for (int f = 0; f < 2; f++) {
            GLenum face = f ? GL_BACK : GL_FRONT;
            for (int p = 0; p < 4; p++) {
                GLfloat v[4];
                snprintf(key, sizeof key, "tile%d %s %s", t, f ? "BACK" : "FRONT", pnn[p]);
                glGetMaterialfv(face, pn[p], v);
                report_f(key, v, 4);
            }
            GLfloat s;
            GLint si, ci[4];
            glGetMaterialfv(face, GL_SHININESS, &s);
            glGetMaterialiv(face, GL_SHININESS, &si);
            snprintf(key, sizeof key, "tile%d %s SHININESS f i", t, f ? "BACK" : "FRONT");
            report(key, "%.6g %d", (double)s, si);
            glGetMaterialiv(face, GL_DIFFUSE, ci);
            snprintf(key, sizeof key, "tile%d %s DIFFUSE iv", t, f ? "BACK" : "FRONT");
            report_i(key, ci, 4);
        }
    }
    report_errors_drain("errors at end");
    finish_and_write(conf_outdir, "material");
    return 0;
}
