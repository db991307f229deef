/* paths.c — lit scenes through the paths the other scenes do not take, one per MODE, 800x600:
 *   wireframe    16 gluSpheres (0.9, 40 slices, 20 stacks; 25,600 triangles) drawn with
 *                glPolygonMode(GL_FRONT_AND_BACK, GL_LINE): lit lines
 *   flat         the same spheres filled, glShadeModel(GL_FLAT): one colour per triangle
 *   two_sided    16 open gluCylinders (0.7, 1.6 high, 40 slices, 8 stacks) tilted so that their
 *                insides show, GL_LIGHT_MODEL_TWO_SIDE with a back material of its own
 *   blended      the spheres filled, diffuse alpha 0.5, glBlendFunc(GL_SRC_ALPHA,
 *                GL_ONE_MINUS_SRC_ALPHA) with the depth test on
 *   strips       a 200 x 100 height field as 100 immediate-mode GL_TRIANGLE_STRIPs of 402 vertices
 *                (glNormal3fv / glVertex3fv; 40,000 triangles)
 *   fogged       the spheres filled in GL_EXP2 fog (density 0.09, grey), the Red Book fog.c's kind
 *                (added in session 19)
 *   labelled     the spheres filled, then a screen of text over them: 40 lines of 90 glyphs of 8x13
 *                pixels drawn with glRasterPos and glBitmap, lighting and depth test off (the way
 *                glutBitmapCharacter labels a scene; added in session 20)
 * Two lights (directional, and positional with attenuation and specular), depth test, smooth
 * shading unless the mode says otherwise. */
#include "bench.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum mode { WIREFRAME, FLAT, TWO_SIDED, BLENDED, STRIPS, FOGGED, LABELLED };

static const char *const names[] = {"wireframe", "flat", "two_sided", "blended", "strips", "fogged", "labelled"};
static enum mode mode;
static GLUquadric *quad;

/* The height field: STRIPS strips of 2 * (COLUMNS + 1) vertices, positions and normals. */
#define COLUMNS 200
#define STRIP_COUNT 100
#define STRIP_VERTICES (2 * (COLUMNS + 1))
static float *field_pos, *field_nrm;

/* The labels' font: 96 glyphs of 13 rows of one byte, a pattern per character. */
static GLubyte font[96][13];

static void make_font(void)
{
    for (int c = 0; c < 96; c++)
        for (int j = 0; j < 13; j++)
            font[c][j] = (GLubyte)(((unsigned)(c + 32) * 2654435761u >> (j % 7)) ^ (0x81u << (j % 3)) ^ (j * 29u));
}

/* 40 lines of 90 glyphs in window coordinates, over whatever was drawn. */
static void labels(void)
{
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glOrtho(0, 800, 0, 600, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int l = 0; l < 40; l++) {
        glColor3f(1, 0.9f - 0.01f * l, 0.3f);
        glRasterPos2i(4, 590 - 14 * l);
        for (int k = 0; k < 90; k++) glBitmap(8, 13, 0, 0, 8.8f, 0, font[(k * 7 + l) % 96]);
    }
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
}

bench_scene scene_describe(const char *m)
{
    bench_scene s = {NULL, 800, 600};
    for (int i = 0; i < (int)(sizeof names / sizeof names[0]); i++) {
        if (m && strcmp(m, names[i]) == 0) {
            s.name = names[i];
            mode = (enum mode)i;
        }
    }
    return s;
}

/* z = h(x, y) over [-4, 4] x [-3, 3] and its unit normal (-dh/dx, -dh/dy, 1) / length. */
static void field_point(float x, float y, float *pos, float *nrm)
{
    float h = 0.3f * sinf(2.0f * x) * cosf(3.0f * y);
    float dx = 0.6f * cosf(2.0f * x) * cosf(3.0f * y), dy = -0.9f * sinf(2.0f * x) * sinf(3.0f * y);
    float len = sqrtf(dx * dx + dy * dy + 1.0f);
    pos[0] = x, pos[1] = y, pos[2] = h;
    nrm[0] = -dx / len, nrm[1] = -dy / len, nrm[2] = 1.0f / len;
}

static void make_field(void)
{
    field_pos = malloc(sizeof(float) * 3 * STRIP_VERTICES * STRIP_COUNT);
    field_nrm = malloc(sizeof(float) * 3 * STRIP_VERTICES * STRIP_COUNT);
    if (!field_pos || !field_nrm) exit(1);
    for (int r = 0; r < STRIP_COUNT; r++)
        for (int c = 0; c <= COLUMNS; c++)
            for (int k = 0; k < 2; k++) {
                int v = r * STRIP_VERTICES + 2 * c + k;
                field_point(-4.0f + 8.0f * c / COLUMNS, -3.0f + 6.0f * (r + 1 - k) / STRIP_COUNT, field_pos + 3 * v,
                            field_nrm + 3 * v);
            }
}

void scene_init(const char *m)
{
    (void)m;
    quad = gluNewQuadric();
    gluQuadricNormals(quad, GLU_SMOOTH);
    bench_mid_view_and_lights();
    bench_material4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
    switch (mode) {
    case WIREFRAME: glPolygonMode(GL_FRONT_AND_BACK, GL_LINE); break;
    case FLAT: glShadeModel(GL_FLAT); break;
    case TWO_SIDED:
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
        bench_material4(GL_BACK, GL_DIFFUSE, 0.2f, 0.6f, 0.9f, 1);
        break;
    case BLENDED:
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        break;
    case STRIPS: make_field(); break;
    case LABELLED: make_font(); break;
    case FOGGED: {
        GLfloat grey[] = {0.5f, 0.5f, 0.55f, 1};
        glEnable(GL_FOG);
        glFogi(GL_FOG_MODE, GL_EXP2);
        glFogf(GL_FOG_DENSITY, 0.09f);
        glFogfv(GL_FOG_COLOR, grey);
        break;
    }
    }
}

static void strips(void)
{
    bench_material4(GL_FRONT, GL_DIFFUSE, 0.6f, 0.5f, 0.3f, 1);
    glPushMatrix();
    glTranslatef(0, 0, -10.0f);
    glRotatef(-30.0f, 1, 0, 0);
    for (int r = 0; r < STRIP_COUNT; r++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int v = r * STRIP_VERTICES; v < (r + 1) * STRIP_VERTICES; v++) {
            glNormal3fv(field_nrm + 3 * v);
            glVertex3fv(field_pos + 3 * v);
        }
        glEnd();
    }
    glPopMatrix();
}

void scene_frame(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (mode == STRIPS) {
        strips();
        return;
    }
    for (int k = 0; k < 16; k++) {
        int i = k % 4, j = k / 4;
        float alpha = mode == BLENDED ? 0.5f : 1.0f;
        bench_material4(GL_FRONT, GL_DIFFUSE, 0.3f + 0.15f * i, 0.3f + 0.15f * j, 0.8f - 0.1f * i, alpha);
        glPushMatrix();
        glTranslatef(-3.3f + 2.2f * i, -2.4f + 1.6f * j, -10.0f);
        if (mode == TWO_SIDED) {
            glRotatef(-60.0f + 8.0f * k, 1, 0.3f, 0);
            glTranslatef(0, 0, -0.8f);
            gluCylinder(quad, 0.7, 0.7, 1.6, 40, 8);
        } else {
            glRotatef(20.0f * k, 1, 1, 0);
            gluSphere(quad, 0.9, 40, 20);
        }
        glPopMatrix();
    }
    if (mode == LABELLED) labels();
}
