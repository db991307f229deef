/* tex_coords.c — texture coordinates and units without texturing: glTexCoord*, glMultiTexCoord* (and the
 * ARB names), glTexCoordPointer / GL_TEXTURE_COORD_ARRAY, glClientActiveTexture, glActiveTexture.
 * 96x32 image, 3 tiles of 32x32. Tile 0: a lit, back-face-culled gluSphere with gluQuadricTexture(GL_TRUE) and GL_TEXTURE_2D
 * enabled (no texture image: nothing changes); tile 1: a smooth quad with glTexCoord2f / glMultiTexCoord2f
 * per vertex; tile 2: glDrawArrays with texture-coordinate arrays on units 0 and 1 and glArrayElement.
 * tex_coords.txt: initial values, CURRENT_TEXTURE_COORDS after every form, units (glMultiTexCoord takes the low 3
 * bits of the target in Mesa), errors, array state per client unit, glInterleavedArrays on another client
 * unit, Begin/End, display lists, glPushAttrib(CURRENT_BIT / TEXTURE_BIT / ENABLE_BIT), glPushClientAttrib. */
#include "../common.h"

static void report_tc(const char *key)
{
    GLfloat c[4];
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, c);
    report_f(key, c, 4);
}

static void report_int(const char *key, GLenum pname)
{
    GLint v;
    glGetIntegerv(pname, &v);
    report(key, "%d", v);
}

static void report_hex(const char *key, GLenum pname)
{
    GLint v;
    glGetIntegerv(pname, &v);
    report(key, "0x%x", v);
}

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 96, 32);
    report_open("tex_coords");
    report_tc("initial");
    report_hex("initial ACTIVE_TEXTURE", GL_ACTIVE_TEXTURE);
    report_hex("initial CLIENT_ACTIVE_TEXTURE", GL_CLIENT_ACTIVE_TEXTURE);
    report_int("MAX_TEXTURE_UNITS", GL_MAX_TEXTURE_UNITS);
    GLfloat rt[4]; glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, rt); report_f("CURRENT_RASTER_TEXTURE_COORDS", rt, 4);
    report_int("initial TEXTURE_COORD_ARRAY_SIZE", GL_TEXTURE_COORD_ARRAY_SIZE);
    report_hex("initial TEXTURE_COORD_ARRAY_TYPE", GL_TEXTURE_COORD_ARRAY_TYPE);
    report_int("initial TEXTURE_COORD_ARRAY_STRIDE", GL_TEXTURE_COORD_ARRAY_STRIDE);
    report("initial TEXTURE_COORD_ARRAY", "%d", glIsEnabled(GL_TEXTURE_COORD_ARRAY));
    report_errors_drain("initial queries");

    glTexCoord1s(3); report_tc("1s 3");
    glTexCoord1i(-7); report_tc("1i -7");
    glTexCoord1f(0.5f); report_tc("1f");
    glTexCoord1d(0.25); report_tc("1d");
    { GLshort v[1] = {9}; glTexCoord1sv(v); report_tc("1sv"); }
    glTexCoord2s(3, 4); report_tc("2s");
    glTexCoord2i(100000, -2); report_tc("2i");
    glTexCoord2f(0.5f, 0.75f); report_tc("2f");
    glTexCoord2d(1.5, -2.5); report_tc("2d");
    { GLint v[2] = {5, 6}; glTexCoord2iv(v); report_tc("2iv"); }
    { GLfloat v[2] = {0.1f, 0.2f}; glTexCoord2fv(v); report_tc("2fv"); }
    glTexCoord3s(1, 2, 3); report_tc("3s");
    glTexCoord3i(4, 5, 6); report_tc("3i");
    glTexCoord3f(0.1f, 0.2f, 0.3f); report_tc("3f");
    { GLdouble v[3] = {7, 8, 9}; glTexCoord3dv(v); report_tc("3dv"); }
    glTexCoord4s(1, 2, 3, 4); report_tc("4s");
    glTexCoord4i(-1, -2, -3, -4); report_tc("4i");
    glTexCoord4f(0.5f, 0.25f, 1, 2); report_tc("4f");
    { GLint iv[4]; glGetIntegerv(GL_CURRENT_TEXTURE_COORDS, iv); report_i("4f as int", iv, 4); }
    glTexCoord4d(1, 2, 3, 4); report_tc("4d");
    { GLfloat v[4] = {4, 3, 2, 1}; glTexCoord4fv(v); report_tc("4fv"); }
    { GLshort v[4] = {8, 7, 6, 5}; glTexCoord4sv(v); report_tc("4sv"); }

    glMultiTexCoord2f(GL_TEXTURE0, 11, 12); report_tc("multi unit 0");
    glMultiTexCoord3f(GL_TEXTURE1, 5, 6, 7);
    glMultiTexCoord4i(GL_TEXTURE2, 1, 2, 3, 4);
    { GLdouble v[2] = {0.5, 1.5}; glMultiTexCoord2dv(GL_TEXTURE3, v); }
    glMultiTexCoord1sARB(GL_TEXTURE5, 42);
    { GLfloat v[3] = {3, 2, 1}; glMultiTexCoord3fvARB(GL_TEXTURE6, v); }
    glMultiTexCoord2f(0x1234, 13, 14); report_error("glMultiTexCoord2f(0x1234)");
    glMultiTexCoord2f(GL_TEXTURE0 + 8, 15, 16); report_error("glMultiTexCoord2f(GL_TEXTURE8)");
    char key[80];
    for (int u = 0; u < 8; u++) {
        glActiveTexture(GL_TEXTURE0 + u);
        snprintf(key, sizeof key, "unit %d", u); report_tc(key);
    }
    glActiveTexture(GL_TEXTURE0);
    report_errors_drain("per-unit queries");

    glActiveTexture(GL_TEXTURE0 + 8); report_error("glActiveTexture(TEXTURE8)");
    report_hex("ACTIVE_TEXTURE after TEXTURE8", GL_ACTIVE_TEXTURE);
    GLfloat junk[4] = {-9, -9, -9, -9};
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, junk); report_error("CURRENT_TEXTURE_COORDS with TEXTURE8 active");
    glActiveTexture(GL_TEXTURE0 + 191); report_error("glActiveTexture(TEXTURE191)");
    glActiveTexture(GL_TEXTURE0 + 192); report_error("glActiveTexture(TEXTURE192)");
    glActiveTexture(0x1234); report_error("glActiveTexture(0x1234)");
    report_hex("ACTIVE_TEXTURE after errors", GL_ACTIVE_TEXTURE);
    glActiveTextureARB(GL_TEXTURE2); report_hex("ACTIVE_TEXTURE after ARB", GL_ACTIVE_TEXTURE);
    glActiveTexture(GL_TEXTURE0);
    glClientActiveTexture(GL_TEXTURE7); report_error("glClientActiveTexture(TEXTURE7)");
    glClientActiveTexture(GL_TEXTURE0 + 8); report_error("glClientActiveTexture(TEXTURE8)");
    glClientActiveTexture(0x1234); report_error("glClientActiveTexture(0x1234)");
    report_hex("CLIENT_ACTIVE_TEXTURE after errors", GL_CLIENT_ACTIVE_TEXTURE);
    glClientActiveTextureARB(GL_TEXTURE0);

    /* ---- arrays ---- */
    static const GLfloat tcd[16] = {0};
    glTexCoordPointer(1, GL_SHORT, 0, tcd); report_error("pointer 1 SHORT");
    glTexCoordPointer(5, GL_FLOAT, 0, tcd); report_error("pointer size 5");
    glTexCoordPointer(0, GL_FLOAT, 0, tcd); report_error("pointer size 0");
    glTexCoordPointer(2, GL_BYTE, 0, tcd); report_error("pointer BYTE");
    glTexCoordPointer(2, GL_UNSIGNED_BYTE, 0, tcd); report_error("pointer UNSIGNED_BYTE");
    glTexCoordPointer(2, GL_UNSIGNED_INT, 0, tcd); report_error("pointer UNSIGNED_INT");
    glTexCoordPointer(2, GL_INT, -4, tcd); report_error("pointer stride -4");
    glTexCoordPointer(3, GL_DOUBLE, 24, tcd); report_error("pointer 3 DOUBLE 24");
    report_int("unit 0 size", GL_TEXTURE_COORD_ARRAY_SIZE);
    report_hex("unit 0 type", GL_TEXTURE_COORD_ARRAY_TYPE);
    report_int("unit 0 stride", GL_TEXTURE_COORD_ARRAY_STRIDE);
    glClientActiveTexture(GL_TEXTURE2);
    glTexCoordPointer(2, GL_INT, 8, tcd + 4);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    report_int("unit 2 size", GL_TEXTURE_COORD_ARRAY_SIZE);
    GLvoid *p; glGetPointerv(GL_TEXTURE_COORD_ARRAY_POINTER, &p); report("unit 2 pointer", "%d", p == (GLvoid *)(tcd + 4));
    glClientActiveTexture(GL_TEXTURE0);
    report_int("unit 0 size again", GL_TEXTURE_COORD_ARRAY_SIZE);
    report("unit 0 enabled", "%d", glIsEnabled(GL_TEXTURE_COORD_ARRAY));
    glGetPointerv(GL_TEXTURE_COORD_ARRAY_POINTER, &p); report("unit 0 pointer", "%d", p == (GLvoid *)tcd);
    glClientActiveTexture(GL_TEXTURE2);
    report("unit 2 enabled", "%d", glIsEnabled(GL_TEXTURE_COORD_ARRAY));
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glClientActiveTexture(GL_TEXTURE5);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glPopClientAttrib();
    report_hex("CLIENT_ACTIVE_TEXTURE after pop", GL_CLIENT_ACTIVE_TEXTURE);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE3);
    static const GLfloat t2v3[10] = {0};
    glInterleavedArrays(GL_T2F_V3F, 0, t2v3);
    report("T2F_V3F unit 3 enabled", "%d", glIsEnabled(GL_TEXTURE_COORD_ARRAY));
    report_int("T2F_V3F unit 3 size", GL_TEXTURE_COORD_ARRAY_SIZE);
    report_int("T2F_V3F unit 3 stride", GL_TEXTURE_COORD_ARRAY_STRIDE);
    glInterleavedArrays(GL_V3F, 0, t2v3);
    report("V3F unit 3 enabled", "%d", glIsEnabled(GL_TEXTURE_COORD_ARRAY));
    glClientActiveTexture(GL_TEXTURE0);
    report("V3F unit 0 enabled", "%d", glIsEnabled(GL_TEXTURE_COORD_ARRAY));
    glDisableClientState(GL_VERTEX_ARRAY);

    /* ---- Begin/End, lists, attribute stack ---- */
    glBegin(GL_POINTS); glTexCoord2f(1, 1); glMultiTexCoord2f(GL_TEXTURE1, 2, 2); glEnd();
    report_error("glTexCoord inside Begin/End");
    glBegin(GL_POINTS); glActiveTexture(GL_TEXTURE1); glEnd(); report_error("glActiveTexture inside Begin/End");
    glBegin(GL_POINTS); glClientActiveTexture(GL_TEXTURE1); glEnd(); report_error("glClientActiveTexture inside Begin/End");
    glBegin(GL_POINTS); glTexCoordPointer(2, GL_FLOAT, 0, tcd); glEnd(); report_error("glTexCoordPointer inside Begin/End");
    report_hex("ACTIVE_TEXTURE after Begin/End", GL_ACTIVE_TEXTURE);
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glTexCoord2f(9, 8);
    glMultiTexCoord3f(GL_TEXTURE1, 1, 2, 3);
    glActiveTexture(GL_TEXTURE1);
    glEndList();
    report_error("compiling");
    report_tc("unit 0 after compiling");
    report_hex("ACTIVE_TEXTURE after compiling", GL_ACTIVE_TEXTURE);
    glCallList(list);
    report_hex("ACTIVE_TEXTURE after glCallList", GL_ACTIVE_TEXTURE);
    report_tc("unit 1 after glCallList");
    glActiveTexture(GL_TEXTURE0);
    report_tc("unit 0 after glCallList");
    glActiveTexture(GL_TEXTURE2);
    glMultiTexCoord2f(GL_TEXTURE2, 5, 6);
    glPushAttrib(GL_CURRENT_BIT);
    glMultiTexCoord2f(GL_TEXTURE2, 7, 8);
    glPopAttrib();
    report_tc("unit 2 after pop CURRENT_BIT");
    glActiveTexture(GL_TEXTURE3);
    glPushAttrib(GL_TEXTURE_BIT);
    glActiveTexture(GL_TEXTURE1);
    glPopAttrib();
    report_hex("ACTIVE_TEXTURE after pop TEXTURE_BIT", GL_ACTIVE_TEXTURE);
    glPushAttrib(GL_ENABLE_BIT);
    glActiveTexture(GL_TEXTURE1);
    glPopAttrib();
    report_hex("ACTIVE_TEXTURE after pop ENABLE_BIT", GL_ACTIVE_TEXTURE);
    glActiveTexture(GL_TEXTURE0);

    /* ---- image ---- */
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    conf_tile(0, 0, 3, 1);
    {
        GLfloat lp[] = {0.3f, 0.4f, 1, 0};
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glLightfv(GL_LIGHT0, GL_POSITION, lp);
        glEnable(GL_CULL_FACE); /* identity projection: the back half would win a depth test */
        glEnable(GL_TEXTURE_2D);
        GLUquadric *q = gluNewQuadric();
        gluQuadricTexture(q, GL_TRUE);
        gluSphere(q, 0.8, 16, 12);
        gluDeleteQuadric(q);
        glDisable(GL_TEXTURE_2D);
        glDisable(GL_CULL_FACE);
        glDisable(GL_LIGHTING);
    }
    conf_tile(1, 0, 3, 1);
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0); glTexCoord2f(0, 0); glVertex2f(-0.8f, -0.8f);
    glColor3f(0, 1, 0); glMultiTexCoord2f(GL_TEXTURE0, 1, 0); glVertex2f(0.8f, -0.8f);
    glColor3f(0, 0, 1); glTexCoord4f(1, 1, 0, 1); glVertex2f(0.8f, 0.8f);
    glColor3f(1, 1, 0); glMultiTexCoord2fARB(GL_TEXTURE1, 0, 1); glVertex2f(-0.8f, 0.8f);
    glEnd();
    conf_tile(2, 0, 3, 1);
    {
        static const GLfloat pos[4][2] = {{-0.8f, -0.8f}, {0.8f, -0.8f}, {-0.8f, 0.8f}, {0.8f, 0.8f}};
        static const GLfloat col[4][3] = {{1, 0.5f, 0}, {0, 0.5f, 1}, {0.5f, 1, 0}, {1, 1, 1}};
        static const GLshort tc0[4][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
        static const GLdouble tc1[4][3] = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {10, 11, 12}};
        glVertexPointer(2, GL_FLOAT, 0, pos);
        glColorPointer(3, GL_FLOAT, 0, col);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glTexCoordPointer(2, GL_SHORT, 0, tc0);
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glClientActiveTexture(GL_TEXTURE1);
        glTexCoordPointer(3, GL_DOUBLE, 0, tc1);
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glClientActiveTexture(GL_TEXTURE0);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        glBegin(GL_TRIANGLES);
        glArrayElement(0); glArrayElement(1); glArrayElement(3);
        glEnd();
        glDisableClientState(GL_COLOR_ARRAY);
        glDisableClientState(GL_VERTEX_ARRAY);
        report_tc("unit 0 after glArrayElement");
        glActiveTexture(GL_TEXTURE1);
        report_tc("unit 1 after glArrayElement");
        glActiveTexture(GL_TEXTURE0);
    }
    conf_check_errors("drawing");
    finish_and_write(conf_outdir, "tex_coords");
    report_errors_drain("end");
    report_close();
    return 0;
}
