/* teapots.c — the Red Book teapots.c 24-material gallery at 500x600, with gluSphere(1.0, 40, 30)
 * stand-ins for the teapots (2,400 triangles each, about the triangle count of a GLUT teapot at grid
 * 10). glOrtho(0, 16, 0, 19.2, -10, 10); LIGHT0 directional (0, 3, 3, 0), ambient (0,0,0,1),
 * diffuse (1,1,1,1); LIGHT_MODEL_AMBIENT 0.2; GL_NORMALIZE, depth test, smooth shading. */
#include "bench.h"

static GLUquadric *quad;

static const float mats[24][10] = {
    /* ambient rgb, diffuse rgb, specular rgb, shininess (x 128) — the classic material table */
    {0.0215f, 0.1745f, 0.0215f, 0.07568f, 0.61424f, 0.07568f, 0.633f, 0.727811f, 0.633f, 0.6f},
    {0.135f, 0.2225f, 0.1575f, 0.54f, 0.89f, 0.63f, 0.316228f, 0.316228f, 0.316228f, 0.1f},
    {0.05375f, 0.05f, 0.06625f, 0.18275f, 0.17f, 0.22525f, 0.332741f, 0.328634f, 0.346435f, 0.3f},
    {0.25f, 0.20725f, 0.20725f, 1.0f, 0.829f, 0.829f, 0.296648f, 0.296648f, 0.296648f, 0.088f},
    {0.1745f, 0.01175f, 0.01175f, 0.61424f, 0.04136f, 0.04136f, 0.727811f, 0.626959f, 0.626959f, 0.6f},
    {0.1f, 0.18725f, 0.1745f, 0.396f, 0.74151f, 0.69102f, 0.297254f, 0.30829f, 0.306678f, 0.1f},
    {0.329412f, 0.223529f, 0.027451f, 0.780392f, 0.568627f, 0.113725f, 0.992157f, 0.941176f, 0.807843f, 0.21794872f},
    {0.2125f, 0.1275f, 0.054f, 0.714f, 0.4284f, 0.18144f, 0.393548f, 0.271906f, 0.166721f, 0.2f},
    {0.25f, 0.25f, 0.25f, 0.4f, 0.4f, 0.4f, 0.774597f, 0.774597f, 0.774597f, 0.6f},
    {0.19125f, 0.0735f, 0.0225f, 0.7038f, 0.27048f, 0.0828f, 0.256777f, 0.137622f, 0.086014f, 0.1f},
    {0.24725f, 0.1995f, 0.0745f, 0.75164f, 0.60648f, 0.22648f, 0.628281f, 0.555802f, 0.366065f, 0.4f},
    {0.19225f, 0.19225f, 0.19225f, 0.50754f, 0.50754f, 0.50754f, 0.508273f, 0.508273f, 0.508273f, 0.4f},
    {0, 0, 0, 0.01f, 0.01f, 0.01f, 0.50f, 0.50f, 0.50f, 0.25f},
    {0, 0.1f, 0.06f, 0.0f, 0.50980392f, 0.50980392f, 0.50196078f, 0.50196078f, 0.50196078f, 0.25f},
    {0, 0, 0, 0.1f, 0.35f, 0.1f, 0.45f, 0.55f, 0.45f, 0.25f},
    {0, 0, 0, 0.5f, 0.0f, 0.0f, 0.7f, 0.6f, 0.6f, 0.25f},
    {0, 0, 0, 0.55f, 0.55f, 0.55f, 0.70f, 0.70f, 0.70f, 0.25f},
    {0, 0, 0, 0.5f, 0.5f, 0.0f, 0.60f, 0.60f, 0.50f, 0.25f},
    {0.02f, 0.02f, 0.02f, 0.01f, 0.01f, 0.01f, 0.4f, 0.4f, 0.4f, 0.078125f},
    {0.0f, 0.05f, 0.05f, 0.4f, 0.5f, 0.5f, 0.04f, 0.7f, 0.7f, 0.078125f},
    {0.0f, 0.05f, 0.0f, 0.4f, 0.5f, 0.4f, 0.04f, 0.7f, 0.04f, 0.078125f},
    {0.05f, 0.0f, 0.0f, 0.5f, 0.4f, 0.4f, 0.7f, 0.04f, 0.04f, 0.078125f},
    {0.05f, 0.05f, 0.05f, 0.5f, 0.5f, 0.5f, 0.7f, 0.7f, 0.7f, 0.078125f},
    {0.05f, 0.05f, 0.0f, 0.5f, 0.5f, 0.4f, 0.7f, 0.7f, 0.04f, 0.078125f},
};

bench_scene scene_describe(const char *mode)
{
    bench_scene s = {mode ? NULL : "teapots", 500, 600};
    return s;
}

void scene_init(const char *mode)
{
    (void)mode;
    quad = gluNewQuadric();
    gluQuadricNormals(quad, GLU_SMOOTH);
    bench_light4(GL_LIGHT0, GL_AMBIENT, 0, 0, 0, 1);
    bench_light4(GL_LIGHT0, GL_DIFFUSE, 1, 1, 1, 1);
    bench_light4(GL_LIGHT0, GL_POSITION, 0, 3, 3, 0);
    {
        GLfloat lma[4] = {0.2f, 0.2f, 0.2f, 1};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lma);
    }
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 16, 0, 19.2, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0, 0, 0, 1);
}

void scene_frame(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int k = 0; k < 24; k++) {
        const float *m = mats[k];
        float x = 2.0f + 4.0f * (k / 6), y = 17.0f - 3.0f * (k % 6);
        bench_material4(GL_FRONT, GL_AMBIENT, m[0], m[1], m[2], 1);
        bench_material4(GL_FRONT, GL_DIFFUSE, m[3], m[4], m[5], 1);
        bench_material4(GL_FRONT, GL_SPECULAR, m[6], m[7], m[8], 1);
        glMaterialf(GL_FRONT, GL_SHININESS, m[9] * 128.0f);
        glPushMatrix();
        glTranslatef(x, y, 0);
        gluSphere(quad, 1.0, 40, 30);
        glPopMatrix();
    }
}
