/* clip_plane.c — user clip planes (glClipPlane, GL_CLIP_PLANEi, glGetClipPlane) on lit geometry.
 * 256x256, 2x2 tiles of 128x128. Projection gluPerspective(50, 1, 1, 10). LIGHT0 white positional at (2,3,4,1),
 * LIGHT1 diffuse (0.3,0.3,0.8) directional (-1,0,1,0); material diffuse (0.8,0.7,0.5), specular 0.6, shininess 12.
 * Planes are given under modelviews that differ from the one used to draw (the plane stays in eye space).
 * Tile 0: smooth sphere under a rotated modelview, one plane (1, 0.3, 0, 0.2) set under the same rotation;
 * Tile 1: flat shading, two-sided lighting (the inside shows back colours), two planes, one set under another
 *   rotation; the sphere is drawn from a display list;
 * Tile 2: a rotated grid of quads (smooth) cut by three planes; a GL_LINE triangle cut by a plane (the edge along
 *   a user plane is drawn); lines and points crossing the plane;
 * Tile 3: a display list that compiles glClipPlane + glEnable; glPushAttrib(GL_TRANSFORM_BIT) around a plane
 *   change; a triangle crossing the near plane and a user plane at once; planes 6 and 7 (MAX_CLIP_PLANES = 8).
 * Report: MAX_CLIP_PLANES, glGetClipPlane values (eye space), errors, enables, attribute-stack restores. */
#include "../common.h"

static void lights(void)
{
    GLfloat lp0[] = {2, 3, 4, 1}, lp1[] = {-1, 0, 1, 0}, ld1[] = {0.3f, 0.3f, 0.8f, 1};
    GLfloat md[] = {0.8f, 0.7f, 0.5f, 1}, ms[] = {0.6f, 0.6f, 0.6f, 1};
    GLfloat bd[] = {0.2f, 0.7f, 0.3f, 1};
    glPushMatrix();
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, lp0);
    glLightfv(GL_LIGHT1, GL_POSITION, lp1);
    glPopMatrix();
    glLightfv(GL_LIGHT1, GL_DIFFUSE, ld1);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, md);
    glMaterialfv(GL_BACK, GL_DIFFUSE, bd);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, ms);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 12);
    glEnable(GL_LIGHTING);
}

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 256, 256);
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    gluPerspective(50, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    lights();

    report_open("clip_plane");
    GLint maxp = 0;
    glGetIntegerv(GL_MAX_CLIP_PLANES, &maxp);
    report_i("MAX_CLIP_PLANES", &maxp, 1);
    GLdouble got[4];

    /* ---- tile 0: one plane, smooth ---- */
    conf_tile(0, 0, 2, 2);
    glLoadIdentity();
    glTranslatef(0, 0, -4);
    glRotatef(35, 1, 1, 0);
    GLdouble p0[] = {1, 0.3, 0, 0.2};
    glClipPlane(GL_CLIP_PLANE0, p0);
    glGetClipPlane(GL_CLIP_PLANE0, got);
    report_d("plane0_eye", got, 4);
    glEnable(GL_CLIP_PLANE0);
    conf_sphere(1.3, 28, 18);
    glDisable(GL_CLIP_PLANE0);

    /* ---- tile 1: flat, two-sided, two planes, list ---- */
    conf_tile(1, 0, 2, 2);
    glShadeModel(GL_FLAT);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLoadIdentity();
    glTranslatef(0, 0, -4);
    glRotatef(-50, 0, 1, 0);
    GLdouble p1[] = {0, -1, 0.4, 0.3};
    glClipPlane(GL_CLIP_PLANE1, p1);
    glLoadIdentity();
    glTranslatef(0, 0, -4);
    glRotatef(20, 0, 0, 1);
    glRotatef(-30, 1, 0, 0);
    GLdouble p2[] = {-1, 0, -0.5, 0.6};
    glClipPlane(GL_CLIP_PLANE2, p2);
    glGetClipPlane(GL_CLIP_PLANE1, got);
    report_d("plane1_eye", got, 4);
    glGetClipPlane(GL_CLIP_PLANE2, got);
    report_d("plane2_eye", got, 4);
    glEnable(GL_CLIP_PLANE1);
    glEnable(GL_CLIP_PLANE2);
    GLuint sphere_list = glGenLists(1);
    glNewList(sphere_list, GL_COMPILE);
    conf_sphere(1.2, 24, 16);
    glEndList();
    glCallList(sphere_list);
    glDisable(GL_CLIP_PLANE1);
    glDisable(GL_CLIP_PLANE2);
    glShadeModel(GL_SMOOTH);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);

    /* ---- tile 2: grid with three planes, LINE triangle, lines and points ---- */
    conf_tile(0, 1, 2, 2);
    glLoadIdentity();
    glTranslatef(0, 0, -4);
    GLdouble q0[] = {1, 1, 0, 0.9}, q1[] = {-1, 0.2, 0, 1.1}, q2[] = {0.1, -1, 0.2, 1.0};
    glClipPlane(GL_CLIP_PLANE3, q0);
    glClipPlane(GL_CLIP_PLANE4, q1);
    glClipPlane(GL_CLIP_PLANE5, q2);
    glEnable(GL_CLIP_PLANE3);
    glEnable(GL_CLIP_PLANE4);
    glEnable(GL_CLIP_PLANE5);
    glPushMatrix();
    glRotatef(-40, 1, 0, 0);
    glRotatef(15, 0, 0, 1);
    conf_grid_quads(-1.4f, -1.4f, 1.4f, 1.4f, 0, 7);
    glPopMatrix();
    glDisable(GL_CLIP_PLANE4);
    glDisable(GL_CLIP_PLANE5);
    glDisable(GL_LIGHTING);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0); glVertex3f(-1.0f, -1.3f, 0.3f);
    glColor3f(0, 1, 1); glVertex3f(1.2f, -1.3f, 0.3f);
    glColor3f(1, 0, 1); glVertex3f(-1.0f, 0.9f, 0.3f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glBegin(GL_LINES);
    glColor3f(1, 0.5f, 0); glVertex3f(-1.5f, 1.2f, 0.5f);
    glColor3f(0, 0.5f, 1); glVertex3f(1.5f, -1.0f, 0.5f);
    glColor3f(1, 1, 1); glVertex3f(-1.8f, 1.0f, 0.5f);
    glColor3f(0, 1, 0); glVertex3f(0.5f, -1.5f, 0.5f);
    glEnd();
    glPointSize(3);
    glBegin(GL_POINTS);
    for (int k = 0; k < 9; k++) {
        glColor3f(1, 0.2f * k, 0.1f);
        glVertex3f(-0.9f + 0.15f * k, -0.3f - 0.05f * k, 0.6f);
    }
    glEnd();
    glPointSize(1);
    glDisable(GL_CLIP_PLANE3);
    glEnable(GL_LIGHTING);

    /* ---- tile 3: compiled glClipPlane, push/pop, near plane + user plane, planes 6 and 7 ---- */
    conf_tile(1, 1, 2, 2);
    glLoadIdentity();
    glTranslatef(0, 0, -3.5f);
    glRotatef(25, 0, 1, 0);
    GLuint plane_list = glGenLists(1);
    GLdouble r0[] = {0.2, 1, 0.3, 0.1};
    glNewList(plane_list, GL_COMPILE);
    glClipPlane((GL_CLIP_PLANE0 + 6), r0);
    glEnable((GL_CLIP_PLANE0 + 6));
    glEndList();
    glGetClipPlane((GL_CLIP_PLANE0 + 6), got);
    report_d("plane6_before_list", got, 4);
    glPushMatrix();
    glRotatef(90, 0, 0, 1); /* the list's plane is transformed when the list runs */
    glCallList(plane_list);
    glPopMatrix();
    glGetClipPlane((GL_CLIP_PLANE0 + 6), got);
    report_d("plane6_from_list", got, 4);
    GLboolean b6 = glIsEnabled((GL_CLIP_PLANE0 + 6));
    report_b("CLIP_PLANE6_enabled", &b6, 1);

    glPushAttrib(GL_TRANSFORM_BIT);
    GLdouble junk[] = {0, 0, -1, -100};
    glClipPlane((GL_CLIP_PLANE0 + 6), junk);
    glDisable((GL_CLIP_PLANE0 + 6));
    glPopAttrib();
    glGetClipPlane((GL_CLIP_PLANE0 + 6), got);
    report_d("plane6_after_pop_transform", got, 4);
    b6 = glIsEnabled((GL_CLIP_PLANE0 + 6));
    report_b("CLIP_PLANE6_after_pop_transform", &b6, 1);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable((GL_CLIP_PLANE0 + 6));
    glEnable((GL_CLIP_PLANE0 + 7));
    glPopAttrib();
    GLboolean b67[2] = {glIsEnabled((GL_CLIP_PLANE0 + 6)), glIsEnabled((GL_CLIP_PLANE0 + 7))};
    report_b("CLIP_PLANE6_7_after_pop_enable", b67, 2);

    GLdouble r1[] = {-1, -0.1, 0, 0.7};
    glClipPlane((GL_CLIP_PLANE0 + 7), r1);
    glEnable((GL_CLIP_PLANE0 + 7));
    conf_sphere(1.1, 20, 14);
    /* a big triangle crossing the near plane (eye z > -1) and plane 7 */
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0.3f, 0.95f); glVertex3f(-0.3f, -0.6f, -0.4f);
    glNormal3f(0.5f, 0.5f, 0.7f); glVertex3f(2.0f, -1.0f, -3.0f);
    glNormal3f(-0.5f, 0.2f, 0.8f); glVertex3f(-1.5f, 1.2f, -2.5f);
    glEnd();
    glDisable((GL_CLIP_PLANE0 + 6));
    glDisable((GL_CLIP_PLANE0 + 7));

    /* ---- state and errors ---- */
    GLboolean bs[2];
    glEnable((GL_CLIP_PLANE0 + 7));
    glGetBooleanv((GL_CLIP_PLANE0 + 7), bs);
    glGetBooleanv(GL_CLIP_PLANE0, bs + 1);
    report_b("get_CLIP_PLANE7_0", bs, 2);
    glDisable((GL_CLIP_PLANE0 + 7));
    GLdouble eq[] = {1, 2, 3, 4};
    glClipPlane(GL_CLIP_PLANE0 + 8, eq);
    report_error("ClipPlane_plane8");
    glClipPlane(GL_CLIP_PLANE0 - 1, eq);
    report_error("ClipPlane_below_plane0");
    got[0] = got[1] = got[2] = got[3] = 42;
    glGetClipPlane(GL_CLIP_PLANE0 + 8, got);
    report_error("GetClipPlane_plane8");
    report_d("GetClipPlane_plane8_untouched", got, 4);
    glEnable(GL_CLIP_PLANE0 + 8);
    report_error("Enable_plane8");
    glBegin(GL_TRIANGLES);
    glClipPlane(GL_CLIP_PLANE0, eq);
    glEnd();
    report_error("ClipPlane_inside_begin");
    glBegin(GL_TRIANGLES);
    glGetClipPlane(GL_CLIP_PLANE0, got);
    glEnd();
    report_error("GetClipPlane_inside_begin");
    glBegin(GL_TRIANGLES);
    glClipPlane(GL_CLIP_PLANE0 + 9, eq);
    glEnd();
    report_error("bad_ClipPlane_inside_begin");
    /* a bad plane compiled into a list: the error comes when the list runs */
    GLuint bad_list = glGenLists(1);
    glNewList(bad_list, GL_COMPILE);
    glClipPlane(GL_CLIP_PLANE0 + 8, eq);
    glEndList();
    report_error("bad_ClipPlane_compiled");
    glCallList(bad_list);
    report_error("bad_ClipPlane_list_called");
    /* singular modelview: Mesa stores the plane as given */
    glLoadIdentity();
    glScalef(0, 1, 1);
    glClipPlane(GL_CLIP_PLANE1, eq);
    glGetClipPlane(GL_CLIP_PLANE1, got);
    report_d("plane1_singular_modelview", got, 4);
    glLoadIdentity();
    glRotatef(30, 0, 0, 1);
    glTranslatef(1, 0, 0);
    glClipPlane(GL_CLIP_PLANE0, eq);
    glGetClipPlane(GL_CLIP_PLANE0, got);
    report_d("plane0_rot_translate", got, 4);
    report_errors_drain("final_errors");
    report_close();

    finish_and_write(conf_outdir, "clip_plane");
    return 0;
}
