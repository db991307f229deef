/* clip_plane_values.c — the exact pixels of triangles cut by user clip planes under projections
 * and modelviews that are not the identity. Two planes (GL_CLIP_PLANE0 and 3) are set and enabled
 * under each of five setups: gluPerspective with gluLookAt; glOrtho with an off-axis rotation;
 * glFrustum followed by a glTranslatef on the projection, with a uniformly scaled modelview; a
 * perspective glLoadMatrixf with a non-uniform scale and a rotation; and a projection changed
 * between glPushMatrix/glPopMatrix around the glClipPlane calls. Each setup reports the
 * eye-space planes (glGetClipPlane, as hex floats so the comparison is exact) and, for 12
 * random smooth triangles each drawn alone into a cleared buffer, the number of pixels written,
 * an FNV-1a hash of their 24-bit depths and one of their RGBA colours (with an `h`: exact).
 * Pins the planes llvmpipe clips against: Mesa brings the plane to eye space with the modelview's
 * inverse and to clip space with the projection's, each computed by Mesa's matrix code (a routine
 * per matrix type, chosen from how the matrix was built); a generic 4x4 inverse moves the cut
 * edge at many pixels.
 * clip_plane_values.txt only; a 96x96 RGBA context with 24 depth bits is current. */
#include "../common.h"

#define S 96

static unsigned rng = 777u;
static float uniform(float lo, float hi) { return conf_uniform(&rng, lo, hi); }

static void triangle_report(const char *key) { conf_report_covered(key, S, S); }

static void plane_report(const char *key, GLenum plane)
{
    GLdouble p[4];
    glGetClipPlane(plane, p);
    report(key, "%a %a %a %a", p[0], p[1], p[2], p[3]);
}

static const char *names[] = {"perspective lookat", "ortho rotated", "frustum translated scaled",
                              "loaded nonuniform", "pushed projection"};

static void setup(int mode)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    switch (mode) {
    case 0: gluPerspective(55, 1.1, 0.7, 9); break;
    case 1: glOrtho(-3, 3.5, -2.5, 3, 0.5, 7); break;
    case 2: glFrustum(-0.6, 0.5, -0.4, 0.7, 1, 9); glTranslatef(0.1f, 0, 0); break;
    case 3: {
        static const GLfloat m[16] = {1.2f, 0.1f, 0, 0, -0.1f, 1.3f, 0, 0, 0.05f, 0.02f, -1.1f, -1, 0, 0, -2.1f, 0};
        glLoadMatrixf(m);
        break;
    }
    case 4: glPushMatrix(); gluPerspective(60, 1, 1, 10); glPushMatrix(); glScalef(1.1f, 0.9f, 1); break;
    }
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    switch (mode) {
    case 0: gluLookAt(1, 2, 5, 0, 0, 0, 0, 1, 0); break;
    case 1: glTranslatef(0.3f, -0.2f, -4); glRotatef(31, 0.3f, 1, 0.2f); break;
    case 2: glTranslatef(0, 0, -4); glRotatef(30, 0, 0, 1); glScalef(1.2f, 1.2f, 1.2f); break;
    case 3: glTranslatef(0, 0, -4); glScalef(1, 2, 0.5f); glRotatef(40, 1, 0, 0); break;
    case 4: glTranslatef(0.2f, 0.1f, -5); glRotatef(-20, 0, 1, 0); break;
    }
    static const GLdouble eq0[4] = {0.3, -0.5, 0.2, 0.1}, eq3[4] = {-0.2, 0.1, 0.4, 0.6};
    glClipPlane(GL_CLIP_PLANE0, eq0);
    glEnable(GL_CLIP_PLANE0);
    glClipPlane(GL_CLIP_PLANE3, eq3);
    glEnable(GL_CLIP_PLANE3);
    if (mode == 4) {
        glMatrixMode(GL_PROJECTION);
        glPopMatrix();
        glMatrixMode(GL_MODELVIEW);
    }
}

int main(int argc, char **argv)
{
    conf_begin(argc, argv, S, S);
    report_open("clip_plane_values");
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glShadeModel(GL_SMOOTH);
    char key[96];
    for (int mode = 0; mode < 5; mode++) {
        setup(mode);
        snprintf(key, sizeof key, "%s plane 0", names[mode]);
        plane_report(key, GL_CLIP_PLANE0);
        snprintf(key, sizeof key, "%s plane 3", names[mode]);
        plane_report(key, GL_CLIP_PLANE3);
        for (int t = 0; t < 12; t++) {
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            glBegin(GL_TRIANGLES);
            for (int k = 0; k < 3; k++) {
                float r = uniform(0, 1), g = uniform(0, 1), b = uniform(0, 1);
                glColor3f(r, g, b);
                float x = uniform(-2, 2), y = uniform(-2, 2), z = uniform(-2, 2);
                glVertex3f(x, y, z);
            }
            glEnd();
            snprintf(key, sizeof key, "%s triangle %d", names[mode], t);
            triangle_report(key);
        }
    }
    report_errors_drain("errors at end");
    report_close();
    return 0;
}
