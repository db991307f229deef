/* polygon_offset.c — glPolygonOffset with GL_POLYGON_OFFSET_FILL (§3.5.5): the depths of filled
 * triangles moved by factor × their largest depth slope + units × the depth buffer's resolution,
 * and what that is for: a decal drawn over a coplanar quad with GL_LESS, a lit sphere whose
 * wireframe is drawn over it (hidden lines).
 *
 * polygon_offset.txt: glGet of the factor and units and glIsEnabled of the three enables (the
 * defaults, after glPolygonOffset, after glPushAttrib(GL_POLYGON_BIT) / changes / glPopAttrib,
 * from a display list), then for eight (factor, units) pairs under glOrtho and glFrustum the
 * 24-bit depths of six random triangles each, as an FNV-1a hash per case (exact: a one-unit
 * difference of one depth changes it), and three each in a 16-bit depth buffer. Pins llvmpipe's offset arithmetic: the slopes from the
 * cross product of the vertex differences, units scaled by 2/(2^bits − 1), added to the
 * interpolated depth.
 * polygon_offset.ppm: the decal and the hidden-line sphere. 96x96 RGBA, 24 depth bits. */
#include "../common.h"

#define S 96

static unsigned rng = 2463534242u;
static float uniform(float lo, float hi) { return conf_uniform(&rng, lo, hi); }

/* glPolygonOffset's (factor, units) pairs of the depth cases, and their projections. */
static const float pairs[8][2] = {{0, 1}, {1, 0}, {2.5f, -3}, {-1, 4}, {1000, 0}, {0.3f, 100}, {-7, -0.5f}, {1e-3f, 1e5f}};
static const char *proj_name[2] = {"ortho", "frustum"};

/* For each projection and pair, the depths of `triangles` random triangles with
 * GL_POLYGON_OFFSET_FILL, reported under keys starting with `prefix`. */
static void offset_depth_cases(const char *prefix, int triangles)
{
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glEnable(GL_POLYGON_OFFSET_FILL);
    for (int proj = 0; proj < 2; proj++)
        for (int pi = 0; pi < 8; pi++) {
            glMatrixMode(GL_PROJECTION);
            glLoadIdentity();
            if (proj == 0) glOrtho(-2, 2, -2, 2, -1, 9);
            else glFrustum(-0.6, 0.7, -0.65, 0.55, 1.2, 9.5);
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            glTranslatef(0.1f, -0.2f, -4.5f);
            glRotatef(37, 0.3f, 1, 0.2f);
            glPolygonOffset(pairs[pi][0], pairs[pi][1]);
            for (int t = 0; t < triangles; t++) {
                glClear(GL_DEPTH_BUFFER_BIT);
                glBegin(GL_TRIANGLES);
                for (int k = 0; k < 3; k++) glVertex3f(uniform(-1.3f, 1.3f), uniform(-1.3f, 1.3f), uniform(-1.3f, 1.3f));
                glEnd();
                char key[96];
                snprintf(key, sizeof key, "%s%s factor %g units %g triangle %d", prefix, proj_name[proj], pairs[pi][0], pairs[pi][1], t);
                conf_report_depths(key, S, S);
            }
        }
}

static void state_report(const char *when)
{
    GLfloat f, u;
    glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &f);
    glGetFloatv(GL_POLYGON_OFFSET_UNITS, &u);
    char key[96];
    snprintf(key, sizeof key, "%s: factor units fill line point", when);
    report(key, "%g %g %d %d %d", f, u, glIsEnabled(GL_POLYGON_OFFSET_FILL), glIsEnabled(GL_POLYGON_OFFSET_LINE),
           glIsEnabled(GL_POLYGON_OFFSET_POINT));
}

int main(int argc, char **argv)
{
    conf_begin(argc, argv, S, S);
    report_open("polygon_offset");

    state_report("defaults");
    glPolygonOffset(1.5f, -2.0f);
    glEnable(GL_POLYGON_OFFSET_FILL);
    state_report("set");
    glPushAttrib(GL_POLYGON_BIT);
    glPolygonOffset(-3.0f, 4.0f);
    glDisable(GL_POLYGON_OFFSET_FILL);
    state_report("changed after push");
    glPopAttrib();
    state_report("popped");
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glPolygonOffset(0.25f, 8.0f);
    glEndList();
    state_report("after compiling a list");
    glCallList(list);
    state_report("after calling it");

    /* Depths of random triangles. */
    offset_depth_cases("", 6);

    /* The image: a decal over a coplanar quad (left), a sphere with its wireframe (right). */
    glDepthFunc(GL_LESS);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -6);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPushMatrix();
    glTranslatef(-1.1f, 0, 0);
    glRotatef(55, 1, 0.3f, 0);
    glColor3f(0.2f, 0.6f, 0.2f);
    glRectf(-0.9f, -0.9f, 0.9f, 0.9f);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1.0f, -1.0f);
    glColor3f(0.9f, 0.3f, 0.1f);
    glRectf(-0.5f, -0.3f, 0.6f, 0.4f);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.0f, 0, 0);
    glRotatef(30, 1, 1, 0);
    GLfloat pos[4] = {1, 2, 3, 0};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    GLUquadric *q = gluNewQuadric();
    glPolygonOffset(1.0f, 1.0f);
    gluSphere(q, 0.9, 16, 12);
    glDisable(GL_LIGHTING);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(1, 1, 1);
    gluSphere(q, 0.9, 16, 12);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    gluDeleteQuadric(q);
    glPopMatrix();

    finish_and_write(conf_outdir, "polygon_offset");

    /* The same depths in a 16-bit depth buffer (units scaled by 2/65535). */
    OSMesaContext ctx16 = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx16) {
        fprintf(stderr, "no 16-bit context\n");
        return 1;
    }
    conf_make_current(ctx16, S, S);
    glViewport(0, 0, S, S);
    offset_depth_cases("16-bit ", 3);
    report_errors_drain("errors at end");
    report_close();
    return 0;
}
