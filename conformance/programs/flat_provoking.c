/* flat_provoking.c — glShadeModel(GL_FLAT) provoking vertex for all 10 primitive types (§2.14.7, Table 2.12).
 * Two images, 240x96 each = 5x2 tiles of 48x48, tile order POINTS, LINES, LINE_STRIP, LINE_LOOP, TRIANGLES,
 * TRIANGLE_STRIP, TRIANGLE_FAN, QUADS, QUAD_STRIP, POLYGON. Each tile: glOrtho(0,48,0,48,-1,1) (pixel units),
 * vertices listed in vert_* below, every vertex a different colour from palette[] (index = vertex number).
 * flat_unlit: lighting off, glColor per vertex.
 * flat_lit: lighting on, white material (diffuse 1, ambient 0), no colour material, LMA 0, three directional
 * lights: LIGHT0 red from +x (1,0,0.3,0), LIGHT1 green from +y (0,1,0.3,0), LIGHT2 blue from +z (0,0,1,0);
 * per-vertex normals differ (normal k = normalize(cos(k), sin(k), 0.6+0.1k) for vertex k), so each vertex has a
 * distinct lit colour. Points/lines vertex coordinates sit on pixel centres (x.5). */
#include "../common.h"

static const float palette[12][3] = {
    {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {1, 0, 1}, {0, 1, 1},
    {1, 0.5f, 0}, {0.5f, 0, 1}, {0, 0.5f, 0.25f}, {0.6f, 0.6f, 0.6f}, {0.3f, 0.2f, 0.1f}, {1, 1, 1}};

typedef struct { GLenum mode; int n; float v[12][2]; } prim;

static const prim prims[10] = {
    {GL_POINTS, 6, {{5.5f, 5.5f}, {15.5f, 10.5f}, {25.5f, 20.5f}, {35.5f, 30.5f}, {40.5f, 40.5f}, {10.5f, 40.5f}}},
    {GL_LINES, 6, {{4.5f, 4.5f}, {40.5f, 12.5f}, {4.5f, 20.5f}, {44.5f, 24.5f}, {10.5f, 44.5f}, {30.5f, 30.5f}}},
    {GL_LINE_STRIP, 5, {{4.5f, 4.5f}, {40.5f, 8.5f}, {12.5f, 24.5f}, {42.5f, 40.5f}, {6.5f, 43.5f}}},
    {GL_LINE_LOOP, 4, {{6.5f, 6.5f}, {40.5f, 8.5f}, {38.5f, 40.5f}, {8.5f, 36.5f}}},
    {GL_TRIANGLES, 6, {{2.3f, 2.1f}, {45.2f, 3.3f}, {4.1f, 22.7f}, {44.6f, 8.2f}, {45.1f, 46.0f}, {6.3f, 45.2f}}},
    {GL_TRIANGLE_STRIP, 6, {{2.2f, 3.1f}, {3.3f, 45.2f}, {17.1f, 2.4f}, {18.3f, 44.1f}, {32.2f, 3.5f}, {45.4f, 44.7f}}},
    {GL_TRIANGLE_FAN, 6, {{24.1f, 24.3f}, {45.2f, 10.1f}, {44.3f, 40.2f}, {20.2f, 46.1f}, {2.2f, 30.3f}, {6.1f, 3.2f}}},
    {GL_QUADS, 8, {{2.2f, 2.3f}, {21.1f, 3.2f}, {20.3f, 45.1f}, {3.4f, 44.2f},
                   {26.2f, 2.1f}, {45.3f, 3.3f}, {44.2f, 45.2f}, {27.1f, 44.4f}}},
    {GL_QUAD_STRIP, 8, {{2.1f, 3.3f}, {2.4f, 44.1f}, {15.2f, 2.2f}, {16.3f, 45.3f},
                        {30.1f, 3.1f}, {31.2f, 44.2f}, {45.3f, 2.4f}, {45.1f, 45.4f}}},
    {GL_POLYGON, 6, {{24.2f, 2.1f}, {44.1f, 14.2f}, {44.3f, 34.1f}, {24.1f, 46.2f}, {3.2f, 34.3f}, {3.1f, 14.4f}}},
};

static void draw_all(int lit)
{
    for (int p = 0; p < 10; p++) {
        conf_tile(p % 5, p / 5, 5, 2);
        glBegin(prims[p].mode);
        for (int k = 0; k < prims[p].n; k++) {
            if (lit) {
                float nx = cosf((float)k), ny = sinf((float)k), nz = 0.6f + 0.1f * k;
                float l = sqrtf(nx * nx + ny * ny + nz * nz);
                glNormal3f(nx / l, ny / l, nz / l);
            } else {
                glColor3fv(palette[k]);
            }
            glVertex2fv(prims[p].v[k]);
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 240, 96);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 48, 0, 48, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glShadeModel(GL_FLAT);
    glClearColor(0.15f, 0.15f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    draw_all(0);
    finish_and_write(conf_outdir, "flat_unlit");

    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    GLfloat zero[] = {0, 0, 0, 1}, one[] = {1, 1, 1, 1};
    GLfloat r[] = {1, 0, 0, 1}, g[] = {0, 1, 0, 1}, b[] = {0, 0, 1, 1};
    GLfloat p0[] = {1, 0, 0.3f, 0}, p1[] = {0, 1, 0.3f, 0}, p2[] = {0, 0, 1, 0};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, zero);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, one);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, r); glLightfv(GL_LIGHT0, GL_POSITION, p0);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, g); glLightfv(GL_LIGHT1, GL_POSITION, p1);
    glLightfv(GL_LIGHT2, GL_DIFFUSE, b); glLightfv(GL_LIGHT2, GL_POSITION, p2);
    glEnable(GL_LIGHT0); glEnable(GL_LIGHT1); glEnable(GL_LIGHT2);
    draw_all(1);
    finish_and_write(conf_outdir, "flat_lit");
    return 0;
}
