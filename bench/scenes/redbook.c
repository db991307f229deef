/* redbook.c — the small classic programs of the Red Book's lighting chapter, frame by frame, chosen
 * by MODE (GLU quadrics stand in for the GLUT solids; sizes and parameters as the programs set them):
 *   light     light.c: one sphere (1.0, 20 slices, 16 stacks), LIGHT0 directional (1, 1, 1, 0),
 *             specular (1, 1, 1, 1), shininess 50, glOrtho(±1.5), 500x500
 *   material  material.c: 12 spheres (1.0, 16, 16) in 3 rows x 4 columns, per sphere glMaterial
 *             ambient / diffuse / specular / shininess / emission, LIGHT0 (0, 3, 2, 0), light
 *             model ambient 0.4, glOrtho(-6, 6, -4.5, 4.5), 600x450
 *   scene     scene.c: a torus stand-in (gluCylinder 0.275 / 0.85, 15 x 15), a cone (gluCylinder
 *             1.0 -> 0, 15 x 15) and a sphere (1.0, 15, 15), rotated 20 degrees, default material,
 *             LIGHT0 (1, 1, 1, 0), glOrtho(±2.5), 500x500
 * Each frame is a glClear and a few hundred to three thousand mostly large triangles: these programs
 * are fill-bound, and the clear and the copy into the application's buffer are a large part of a
 * frame. */
#include "bench.h"

#include <string.h>

static GLUquadric *quad;
static enum { LIGHT, MATERIAL, SCENE } prog;

bench_scene scene_describe(const char *mode)
{
    bench_scene s = {NULL, 500, 500};
    if (mode && strcmp(mode, "light") == 0) s.name = "redbook_light";
    if (mode && strcmp(mode, "material") == 0) {
        s.name = "redbook_material";
        s.width = 600;
        s.height = 450;
    }
    if (mode && strcmp(mode, "scene") == 0) s.name = "redbook_scene";
    return s;
}

void scene_init(const char *mode)
{
    prog = strcmp(mode, "material") == 0 ? MATERIAL : strcmp(mode, "scene") == 0 ? SCENE : LIGHT;
    quad = gluNewQuadric();
    gluQuadricNormals(quad, GLU_SMOOTH);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    /* glOrtho(-x, x, -y, y, -10, 10) as each program sets it for its window */
    static const double extent[3][2] = {{1.5, 1.5}, {6, 4.5}, {2.5, 2.5}};
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-extent[prog][0], extent[prog][0], -extent[prog][1], extent[prog][1], -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* LIGHT0 keeps its defaults (ambient black, diffuse and specular white), which material.c and
     * scene.c also set explicitly; only its direction differs. */
    switch (prog) {
    case LIGHT:
        bench_light4(GL_LIGHT0, GL_POSITION, 1, 1, 1, 0);
        bench_material4(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
        glMaterialf(GL_FRONT, GL_SHININESS, 50);
        break;
    case MATERIAL: {
        GLfloat lma[4] = {0.4f, 0.4f, 0.4f, 1};
        bench_light4(GL_LIGHT0, GL_POSITION, 0, 3, 2, 0);
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lma);
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
        glClearColor(0, 0.1f, 0.1f, 0);
        break;
    }
    case SCENE:
        bench_light4(GL_LIGHT0, GL_POSITION, 1, 1, 1, 0);
        break;
    }
}

/* material.c's sphere at column c, row r: rows no ambient / grey ambient / yellow ambient, columns
 * diffuse only / + low-shininess specular / + high-shininess specular / + emission. */
static void material_sphere(int r, int c)
{
    static const float ambient[3][3] = {{0, 0, 0}, {0.7f, 0.7f, 0.7f}, {0.8f, 0.8f, 0.2f}};
    glPushMatrix();
    glTranslatef(-3.75f + 2.5f * c, 3.0f - 3.0f * r, 0);
    bench_material4(GL_FRONT, GL_AMBIENT, ambient[r][0], ambient[r][1], ambient[r][2], 1);
    bench_material4(GL_FRONT, GL_DIFFUSE, 0.1f, 0.5f, 0.8f, 1);
    if (c == 1 || c == 2) bench_material4(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
    else bench_material4(GL_FRONT, GL_SPECULAR, 0, 0, 0, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, c == 1 ? 5.0f : c == 2 ? 100.0f : 0.0f);
    if (c == 3) bench_material4(GL_FRONT, GL_EMISSION, 0.3f, 0.2f, 0.2f, 0);
    else bench_material4(GL_FRONT, GL_EMISSION, 0, 0, 0, 1);
    gluSphere(quad, 1.0, 16, 16);
    glPopMatrix();
}

void scene_frame(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    switch (prog) {
    case LIGHT:
        gluSphere(quad, 1.0, 20, 16);
        break;
    case MATERIAL:
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 4; c++) material_sphere(r, c);
        break;
    case SCENE:
        glPushMatrix();
        glRotatef(20, 1, 0, 0);
        glPushMatrix();
        glTranslatef(-0.75f, 0.5f, 0);
        glRotatef(90, 1, 0, 0);
        gluCylinder(quad, 0.275, 0.85, 1.0, 15, 15);
        glPopMatrix();
        glPushMatrix();
        glTranslatef(-0.75f, -0.5f, 0);
        glRotatef(270, 1, 0, 0);
        gluCylinder(quad, 1.0, 0.0, 2.0, 15, 15);
        glPopMatrix();
        glPushMatrix();
        glTranslatef(0.75f, 0, -1);
        gluSphere(quad, 1.0, 15, 15);
        glPopMatrix();
        glPopMatrix();
        break;
    }
}
