/* fill_large.c — fill-bound: 3 big lit spheres (gluSphere 64 x 32) over a lit floor quad, filling most
 * of a 1920x1080 frame. Two lights (one directional, one positional with attenuation), smooth shading,
 * depth test, local viewer off. */
#include "bench.h"

static GLUquadric *quad;

bench_scene scene_describe(const char *mode)
{
    bench_scene s = {mode ? NULL : "fill_large", 1920, 1080};
    return s;
}

void scene_init(const char *mode)
{
    (void)mode;
    quad = gluNewQuadric();
    gluQuadricNormals(quad, GLU_SMOOTH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, 1920.0 / 1080.0, 1.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    bench_light4(GL_LIGHT0, GL_POSITION, 0.4f, 1.0f, 0.6f, 0.0f);
    bench_light4(GL_LIGHT0, GL_DIFFUSE, 0.7f, 0.7f, 0.7f, 1);
    bench_light4(GL_LIGHT1, GL_POSITION, -3.0f, 4.0f, -4.0f, 1.0f);
    bench_light4(GL_LIGHT1, GL_DIFFUSE, 0.6f, 0.4f, 0.2f, 1);
    bench_light4(GL_LIGHT1, GL_SPECULAR, 0.8f, 0.7f, 0.5f, 1);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.1f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glClearColor(0.1f, 0.1f, 0.15f, 1);
}

void scene_frame(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    /* floor: one quad y = -2.5 spanning the view */
    bench_material4(GL_FRONT, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1);
    bench_material4(GL_FRONT, GL_DIFFUSE, 0.5f, 0.6f, 0.5f, 1);
    bench_material4(GL_FRONT, GL_SPECULAR, 0.2f, 0.2f, 0.2f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);
    glBegin(GL_QUADS);
    glNormal3f(0, 1, 0);
    glVertex3f(-40, -2.5f, -1);
    glVertex3f(40, -2.5f, -1);
    glVertex3f(40, -2.5f, -60);
    glVertex3f(-40, -2.5f, -60);
    glEnd();
    static const float place[3][4] = {{-3.6f, 0.0f, -8.0f, 2.4f}, {0.6f, 0.4f, -7.0f, 2.6f}, {4.2f, -0.2f, -8.5f, 2.3f}};
    static const float col[3][3] = {{0.8f, 0.2f, 0.2f}, {0.2f, 0.7f, 0.3f}, {0.2f, 0.3f, 0.9f}};
    for (int k = 0; k < 3; k++) {
        bench_material4(GL_FRONT, GL_DIFFUSE, col[k][0], col[k][1], col[k][2], 1);
        bench_material4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
        glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
        glPushMatrix();
        glTranslatef(place[k][0], place[k][1], place[k][2]);
        gluSphere(quad, place[k][3], 64, 32);
        glPopMatrix();
    }
}
