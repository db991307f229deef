/* spheres_8lights.c — vertex-bound: 36 lit gluSpheres (48 slices x 24 stacks = 2,304 triangles each,
 * 82,944 in all) in a 6x6 grid under all 8 lights, 800x600.
 * Lights: 0 and 1 directional, 2 positional with constant + linear attenuation, 3 positional with
 * quadratic attenuation, 4 spot (cutoff 30, exponent 0), 5 spot (cutoff 45, exponent 20, quadratic
 * attenuation), 6 spot (cutoff 60, exponent 5, linear attenuation), 7 positional near the eye.
 * Local viewer on, two-sided off, smooth shading,
 * depth test, GL_NORMALIZE. Every sphere has its own material (specular, shininess, emission). */
#include "bench.h"

#include <GL/glu.h>

static GLUquadric *quad;

bench_scene scene_describe(const char *mode)
{
    bench_scene s = {mode ? NULL : "spheres_8lights", 800, 600};
    return s;
}

void scene_init(const char *mode)
{
    (void)mode;
    quad = gluNewQuadric();
    gluQuadricNormals(quad, GLU_SMOOTH);
    gluQuadricDrawStyle(quad, GLU_FILL);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 800.0 / 600.0, 1.0, 50.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* lights placed in eye space (identity modelview) */
    bench_light4(GL_LIGHT0, GL_POSITION, 0.3f, 0.5f, 1.0f, 0.0f);
    bench_light4(GL_LIGHT0, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1);
    bench_light4(GL_LIGHT0, GL_SPECULAR, 0.4f, 0.4f, 0.4f, 1);

    bench_light4(GL_LIGHT1, GL_POSITION, -1.0f, 0.2f, 0.4f, 0.0f);
    bench_light4(GL_LIGHT1, GL_DIFFUSE, 0.1f, 0.15f, 0.4f, 1);
    bench_light4(GL_LIGHT1, GL_SPECULAR, 0.2f, 0.2f, 0.5f, 1);
    bench_light4(GL_LIGHT1, GL_AMBIENT, 0.02f, 0.02f, 0.05f, 1);

    bench_light4(GL_LIGHT2, GL_POSITION, 4.0f, 3.0f, -8.0f, 1.0f);
    bench_light4(GL_LIGHT2, GL_DIFFUSE, 0.6f, 0.3f, 0.1f, 1);
    bench_light4(GL_LIGHT2, GL_SPECULAR, 0.6f, 0.5f, 0.3f, 1);
    glLightf(GL_LIGHT2, GL_CONSTANT_ATTENUATION, 0.5f);
    glLightf(GL_LIGHT2, GL_LINEAR_ATTENUATION, 0.1f);

    bench_light4(GL_LIGHT3, GL_POSITION, -4.0f, -3.0f, -10.0f, 1.0f);
    bench_light4(GL_LIGHT3, GL_DIFFUSE, 0.2f, 0.6f, 0.2f, 1);
    bench_light4(GL_LIGHT3, GL_SPECULAR, 0.3f, 0.6f, 0.3f, 1);
    glLightf(GL_LIGHT3, GL_QUADRATIC_ATTENUATION, 0.02f);

    bench_light4(GL_LIGHT4, GL_POSITION, 0.0f, 6.0f, -6.0f, 1.0f);
    bench_light4(GL_LIGHT4, GL_DIFFUSE, 0.7f, 0.7f, 0.6f, 1);
    bench_light4(GL_LIGHT4, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1);
    {
        GLfloat dir[3] = {0.0f, -1.0f, -0.6f};
        glLightfv(GL_LIGHT4, GL_SPOT_DIRECTION, dir);
    }
    glLightf(GL_LIGHT4, GL_SPOT_CUTOFF, 30.0f);

    bench_light4(GL_LIGHT5, GL_POSITION, -5.0f, 0.0f, -4.0f, 1.0f);
    bench_light4(GL_LIGHT5, GL_DIFFUSE, 0.8f, 0.2f, 0.6f, 1);
    bench_light4(GL_LIGHT5, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
    {
        GLfloat dir[3] = {1.0f, 0.0f, -0.8f};
        glLightfv(GL_LIGHT5, GL_SPOT_DIRECTION, dir);
    }
    glLightf(GL_LIGHT5, GL_SPOT_CUTOFF, 45.0f);
    glLightf(GL_LIGHT5, GL_SPOT_EXPONENT, 20.0f);
    glLightf(GL_LIGHT5, GL_QUADRATIC_ATTENUATION, 0.01f);

    bench_light4(GL_LIGHT6, GL_POSITION, 5.0f, -4.0f, -5.0f, 1.0f);
    bench_light4(GL_LIGHT6, GL_DIFFUSE, 0.3f, 0.5f, 0.9f, 1);
    bench_light4(GL_LIGHT6, GL_SPECULAR, 0.3f, 0.4f, 0.6f, 1);
    {
        GLfloat dir[3] = {-0.7f, 0.6f, -0.9f};
        glLightfv(GL_LIGHT6, GL_SPOT_DIRECTION, dir);
    }
    glLightf(GL_LIGHT6, GL_SPOT_CUTOFF, 60.0f);
    glLightf(GL_LIGHT6, GL_SPOT_EXPONENT, 5.0f);
    glLightf(GL_LIGHT6, GL_LINEAR_ATTENUATION, 0.05f);

    bench_light4(GL_LIGHT7, GL_POSITION, 0.0f, 0.0f, 3.0f, 1.0f);
    bench_light4(GL_LIGHT7, GL_DIFFUSE, 0.15f, 0.15f, 0.15f, 1);
    bench_light4(GL_LIGHT7, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1);
    glLightf(GL_LIGHT7, GL_LINEAR_ATTENUATION, 0.08f);

    bench_light4(GL_LIGHT0, GL_AMBIENT, 0.05f, 0.05f, 0.05f, 1);
    {
        GLfloat lma[4] = {0.1f, 0.1f, 0.1f, 1};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lma);
    }
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glEnable(GL_LIGHTING);
    for (int i = 0; i < 8; i++) glEnable(GL_LIGHT0 + i);
    glEnable(GL_NORMALIZE);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.05f, 0.05f, 0.1f, 1);
}

void scene_frame(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int k = 0; k < 36; k++) {
        int i = k % 6, j = k / 6;
        float t = k / 35.0f;
        bench_material4(GL_FRONT, GL_AMBIENT, 0.2f + 0.3f * t, 0.2f, 0.5f - 0.3f * t, 1);
        bench_material4(GL_FRONT, GL_DIFFUSE, 0.4f + 0.5f * t, 0.6f - 0.3f * t, 0.3f + 0.4f * (i / 5.0f), 1);
        bench_material4(GL_FRONT, GL_SPECULAR, 0.3f + 0.1f * j, 0.3f + 0.1f * j, 0.3f + 0.1f * j, 1);
        bench_material4(GL_FRONT, GL_EMISSION, 0.02f * (k % 3), 0.0f, 0.01f * (k % 4), 1);
        glMaterialf(GL_FRONT, GL_SHININESS, 4.0f + 3.5f * k);
        glPushMatrix();
        glTranslatef(-5.0f + 2.0f * i, -3.75f + 1.5f * j, -14.0f);
        glRotatef(17.0f * k, 0.3f, 1.0f, 0.2f);
        gluSphere(quad, 0.75, 48, 24);
        glPopMatrix();
    }
}
