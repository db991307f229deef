/* depth_clipped.c — the depth (and colour) values of triangles the clipper cuts: random smooth
 * triangles crossing the near plane under gluPerspective (default, and glDepthRange(0.1, 0.7) with
 * an offset viewport), wide ones crossing the near, far and side planes, ones the near plane of a
 * rotated glFrustum cuts obliquely, and triangles with a vertex exactly on the near or far plane
 * (distance 0). Each triangle is drawn alone into a cleared buffer; a case reports how many
 * pixels were written, an FNV-1a hash of their 24-bit depths and one of their RGBA colours
 * (written with an `h` so the comparison is exact).
 * Pins how the clipper makes its vertices: llvmpipe interpolates a new vertex from the edge's end
 * nearer to the plane (always interpolating from the outside end puts about one triangle in ten
 * one or more depth units off at most of its pixels), and a vertex on the plane counts as inside
 * and makes no new vertex on an edge from inside.
 * depth_clipped.txt only; a 96x96 RGBA context with 24 depth bits is current. */
#include "../common.h"

#define S 96

static unsigned rng = 2891336453u;
static float uniform(float lo, float hi) { return conf_uniform(&rng, lo, hi); }

static void clipped_report(const char *key) { conf_report_covered(key, S, S); }

static void random_color(void)
{
    float r = uniform(0, 1), g = uniform(0, 1), b = uniform(0, 1);
    glColor3f(r, g, b);
}

/* One triangle whose vertices have eye z in [z0, z1] and x, y within ±spread·|z| (inside the
 * 60° frustum for spread < 0.577), drawn and reported. */
static void eye_triangle(const char *key, float z0, float z1, float spread)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 3; k++) {
        float z = uniform(z0, z1);
        float x = uniform(-spread, spread) * -z, y = uniform(-spread, spread) * -z;
        random_color();
        glVertex3f(x, y, z);
    }
    glEnd();
    clipped_report(key);
}

int main(int argc, char **argv)
{
    conf_begin(argc, argv, S, S);
    report_open("depth_clipped");
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glShadeModel(GL_SMOOTH);
    char key[64];

    /* Near plane at eye z = -1: about two triangles in three have a vertex in front of it. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int t = 0; t < 16; t++) {
        snprintf(key, sizeof key, "near triangle %d", t);
        eye_triangle(key, -3.0f, -0.2f, 0.6f);
    }
    /* The same under a non-default depth range and an offset viewport. */
    glDepthRange(0.1, 0.7);
    glViewport(7, 3, 81, 85);
    for (int t = 0; t < 8; t++) {
        snprintf(key, sizeof key, "near range viewport triangle %d", t);
        eye_triangle(key, -3.0f, -0.2f, 0.6f);
    }
    glDepthRange(0.0, 1.0);
    glViewport(0, 0, S, S);

    /* Near, far and side planes together: wide triangles from in front of the near plane to
     * beyond the far one (eye z -0.3 .. -12 with far = 10). */
    for (int t = 0; t < 8; t++) {
        snprintf(key, sizeof key, "all planes triangle %d", t);
        eye_triangle(key, -12.0f, -0.3f, 1.2f);
    }

    /* A rotated glFrustum: the near plane cuts the triangles obliquely. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.7, -0.65, 0.55, 1.2, 9.5);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.1f, -0.2f, -2.0f);
    glRotatef(37, 0.3f, 1, 0.2f);
    for (int t = 0; t < 8; t++) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glBegin(GL_TRIANGLES);
        for (int k = 0; k < 3; k++) {
            float x = uniform(-1.3f, 1.3f), y = uniform(-1.3f, 1.3f), z = uniform(-1.3f, 1.3f);
            random_color();
            glVertex3f(x, y, z);
        }
        glEnd();
        snprintf(key, sizeof key, "frustum triangle %d", t);
        clipped_report(key);
    }

    /* A projection whose near and far planes, at eye z = -1.5 and -3, are met exactly in float
     * (clip z = -3·z_eye - 6, w = -z_eye): one vertex exactly on the near or the far plane (at
     * distance 0 from it), the vertex before it inside the view volume and the one after it
     * outside, beyond the same plane. An edge from inside to the vertex on the plane cuts
     * nothing (were it cut, the new vertex would be that vertex again with the clipper's
     * unfused window transform, and the fan would use it). */
    static const GLfloat exact_planes[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -3, -1, 0, 0, -6, 0};
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(exact_planes);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int t = 0; t < 32; t++) {
        int on = t % 3, far = t & 4;
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glBegin(GL_TRIANGLES);
        for (int k = 0; k < 3; k++) {
            float z;
            if (k == on) z = far ? -3.0f : -1.5f;
            else if (k == (on + 2) % 3) z = uniform(-2.9f, -1.6f);
            else z = far ? uniform(-4.5f, -3.1f) : uniform(-1.4f, -0.6f);
            float x = uniform(-0.8f, 0.8f) * -z, y = uniform(-0.8f, 0.8f) * -z;
            random_color();
            glVertex3f(x, y, z);
        }
        glEnd();
        snprintf(key, sizeof key, "on the %s plane triangle %d", far ? "far" : "near", t);
        clipped_report(key);
    }

    report_errors_drain("errors at end");
    report_close();
    return 0;
}
