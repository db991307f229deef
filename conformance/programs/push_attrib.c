/* push_attrib.c — glPushAttrib/glPopAttrib with LIGHTING, ENABLE, CURRENT, POLYGON, TRANSFORM, VIEWPORT,
 * DEPTH_BUFFER and COLOR_BUFFER bits. For each bit: set a known state A, push the bit, change the state to B
 * (including state NOT covered by that bit), pop, and report the values (covered state back to A, uncovered stays B).
 * Then an image (128x128) drawn after all pops: a lit sphere (gluSphere(0.8,20,14)) and an unlit quad, so restored
 * state must also be effective, not only reported. push_attrib.txt holds the queries. */
#include "../common.h"

static void rep4f(const char *k, GLenum p) { GLfloat v[4]; glGetFloatv(p, v); report_f(k, v, 4); }
static void rep1i(const char *k, GLenum p) { GLint v; glGetIntegerv(p, &v); report(k, "0x%04x", v); }
static void repen(const char *k, GLenum p) { report(k, "%s", glIsEnabled(p) ? "TRUE" : "FALSE"); }

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 128, 128);
    report_open("push_attrib");
    GLfloat red[] = {1, 0, 0, 1}, blue[] = {0, 0, 1, 1}, v[4];

    /* LIGHTING_BIT: materials, lights, light model, shade model, colour material, lighting enables */
    glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, red);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_LIGHTING);
    glPushAttrib(GL_LIGHTING_BIT);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, blue);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, blue);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glShadeModel(GL_FLAT);
    glColorMaterial(GL_FRONT, GL_EMISSION);
    glDisable(GL_LIGHTING);
    glEnable(GL_LIGHT3);
    glEnable(GL_CULL_FACE);                 /* not LIGHTING_BIT */
    glPopAttrib();
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v); report_f("LIGHTING: FRONT DIFFUSE", v, 4);
    glGetLightfv(GL_LIGHT1, GL_DIFFUSE, v); report_f("LIGHTING: LIGHT1 DIFFUSE", v, 4);
    rep1i("LIGHTING: TWO_SIDE", GL_LIGHT_MODEL_TWO_SIDE);
    rep1i("LIGHTING: SHADE_MODEL", GL_SHADE_MODEL);
    rep1i("LIGHTING: COLOR_MATERIAL_PARAMETER", GL_COLOR_MATERIAL_PARAMETER);
    repen("LIGHTING: LIGHTING", GL_LIGHTING);
    repen("LIGHTING: LIGHT3", GL_LIGHT3);
    repen("LIGHTING: CULL_FACE (not covered)", GL_CULL_FACE);
    glDisable(GL_CULL_FACE);

    /* ENABLE_BIT */
    glEnable(GL_DEPTH_TEST);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glEnable(GL_NORMALIZE);
    glDisable(GL_LIGHTING);
    glDepthFunc(GL_GREATER);                /* not ENABLE_BIT */
    glPopAttrib();
    repen("ENABLE: DEPTH_TEST", GL_DEPTH_TEST);
    repen("ENABLE: BLEND", GL_BLEND);
    repen("ENABLE: NORMALIZE", GL_NORMALIZE);
    repen("ENABLE: LIGHTING", GL_LIGHTING);
    rep1i("ENABLE: DEPTH_FUNC (not covered)", GL_DEPTH_FUNC);
    glDepthFunc(GL_LESS);

    /* CURRENT_BIT */
    glColor4f(0.1f, 0.2f, 0.3f, 0.4f);
    glNormal3f(0, 1, 0);
    glPushAttrib(GL_CURRENT_BIT);
    glColor4f(0.9f, 0.8f, 0.7f, 0.6f);
    glNormal3f(1, 0, 0);
    glPopAttrib();
    rep4f("CURRENT: COLOR", GL_CURRENT_COLOR);
    glGetFloatv(GL_CURRENT_NORMAL, v); report_f("CURRENT: NORMAL", v, 3);
    glColor4f(1, 1, 1, 1);
    glNormal3f(0, 0, 1);

    /* POLYGON_BIT */
    glPushAttrib(GL_POLYGON_BIT);
    glPolygonMode(GL_FRONT, GL_LINE);
    glCullFace(GL_FRONT);
    glFrontFace(GL_CW);
    glEnable(GL_CULL_FACE);
    glPopAttrib();
    { GLint pm[2]; glGetIntegerv(GL_POLYGON_MODE, pm); report("POLYGON: POLYGON_MODE", "0x%04x 0x%04x", pm[0], pm[1]); }
    rep1i("POLYGON: CULL_FACE_MODE", GL_CULL_FACE_MODE);
    rep1i("POLYGON: FRONT_FACE", GL_FRONT_FACE);
    repen("POLYGON: CULL_FACE", GL_CULL_FACE);

    /* TRANSFORM_BIT: matrix mode, normalize, rescale normal — NOT the matrices */
    glMatrixMode(GL_MODELVIEW);
    glPushAttrib(GL_TRANSFORM_BIT);
    glMatrixMode(GL_PROJECTION);
    glEnable(GL_NORMALIZE);
    glEnable(GL_RESCALE_NORMAL);
    glTranslatef(0.25f, 0, 0);              /* the projection matrix is not covered */
    glPopAttrib();
    rep1i("TRANSFORM: MATRIX_MODE", GL_MATRIX_MODE);
    repen("TRANSFORM: NORMALIZE", GL_NORMALIZE);
    repen("TRANSFORM: RESCALE_NORMAL", GL_RESCALE_NORMAL);
    { GLfloat m[16]; glGetFloatv(GL_PROJECTION_MATRIX, m); report_f("TRANSFORM: PROJECTION_MATRIX (not covered)", m, 16); }
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glMatrixMode(GL_MODELVIEW);

    /* VIEWPORT_BIT */
    glViewport(0, 0, 128, 128);
    glDepthRange(0, 1);
    glPushAttrib(GL_VIEWPORT_BIT);
    glViewport(10, 20, 30, 40);
    glDepthRange(0.25, 0.75);
    glPopAttrib();
    { GLint vp[4]; glGetIntegerv(GL_VIEWPORT, vp); report_i("VIEWPORT: VIEWPORT", vp, 4); }
    { GLfloat dr[2]; glGetFloatv(GL_DEPTH_RANGE, dr); report_f("VIEWPORT: DEPTH_RANGE", dr, 2); }

    /* DEPTH_BUFFER_BIT */
    glPushAttrib(GL_DEPTH_BUFFER_BIT);
    glDepthFunc(GL_ALWAYS);
    glDepthMask(GL_FALSE);
    glClearDepth(0.5);
    glDisable(GL_DEPTH_TEST);
    glPopAttrib();
    rep1i("DEPTH: DEPTH_FUNC", GL_DEPTH_FUNC);
    { GLboolean b; glGetBooleanv(GL_DEPTH_WRITEMASK, &b); report("DEPTH: WRITEMASK", "%d", b); }
    { GLfloat c; glGetFloatv(GL_DEPTH_CLEAR_VALUE, &c); report("DEPTH: CLEAR_VALUE", "%g", c); }
    repen("DEPTH: DEPTH_TEST", GL_DEPTH_TEST);

    /* COLOR_BUFFER_BIT */
    glClearColor(0.1f, 0.1f, 0.2f, 1);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glClearColor(1, 1, 0, 1);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glEnable(GL_DITHER);
    glPopAttrib();
    rep4f("COLOR: CLEAR_VALUE", GL_COLOR_CLEAR_VALUE);
    repen("COLOR: BLEND", GL_BLEND);
    rep1i("COLOR: BLEND_SRC", GL_BLEND_SRC);
    { GLboolean m[4]; glGetBooleanv(GL_COLOR_WRITEMASK, m); report_b("COLOR: WRITEMASK", m, 4); }
    repen("COLOR: DITHER", GL_DITHER);
    rep1i("ATTRIB_STACK_DEPTH at end", GL_ATTRIB_STACK_DEPTH);

    /* image with the restored state: LIGHTING on, DEPTH_TEST on, smooth, red front diffuse */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1, 1, -1, 1, -2, 2);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_LIGHT0);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glDisable(GL_LIGHTING);
    glColor3f(0, 1, 0);
    glBegin(GL_QUADS);
    glVertex3f(-0.95f, -0.95f, -1); glVertex3f(0.2f, -0.95f, -1); glVertex3f(0.2f, 0.2f, -1); glVertex3f(-0.95f, 0.2f, -1);
    glEnd();
    glPopAttrib();
    conf_sphere(0.8, 20, 14);
    report_errors_drain("errors at end");
    finish_and_write(conf_outdir, "push_attrib");
    return 0;
}
