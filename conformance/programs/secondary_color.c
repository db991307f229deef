/* secondary_color.c — glSecondaryColor* (GL 1.4), glSecondaryColorPointer and GL_SECONDARY_COLOR_ARRAY.
 * 128x64 image, 4x2 tiles of 32x32, identity matrices, primary colour (0.2, 0.25, 0.3) unless said otherwise.
 * Tiles: 0 COLOR_SUM on, lighting off, glSecondaryColor3f(0.5, 0, 0.25) for a quad; 1 COLOR_SUM on, a smooth
 * quad with a different secondary colour per vertex (set between the vertices); 2 the same quad FLAT (provoking =
 * last vertex); 3 COLOR_SUM off (secondary ignored); 4 lighting on (LIGHT0, separate specular): the current
 * secondary colour is ignored; 5 glDrawArrays with a UBYTE secondary colour array (size 3, stride 4) and
 * COLOR_SUM on, over a 2-triangle strip; 6 glDrawElements with a FLOAT secondary array (size 4) plus a quad
 * through glArrayElement; 7 a display list holding glSecondaryColor calls inside Begin/End, called after the
 * current secondary colour changed, and out-of-range values (2, -1, 0.5) (clamped before the sum).
 * secondary_color.txt: CURRENT_SECONDARY_COLOR after every type of call (alpha stays 1), glPushAttrib(CURRENT_BIT),
 * array state queries, glSecondaryColorPointer errors, glPushClientAttrib. */
#define GL_GLEXT_PROTOTYPES
#include "../common.h"

static void quad_vertices(void)
{
    glVertex2f(-0.8f, -0.8f); glVertex2f(0.8f, -0.8f); glVertex2f(0.8f, 0.8f); glVertex2f(-0.8f, 0.8f);
}

static void report_sc(const char *key)
{
    GLfloat c[4];
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, c);
    report_f(key, c, 4);
}

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 128, 64);
    report_open("secondary_color");
    report_sc("initial");
    GLint iv[4]; glGetIntegerv(GL_CURRENT_SECONDARY_COLOR, iv); report_i("initial as int", iv, 4);
    glSecondaryColor3b(1, 0, -128); report_sc("3b 1 0 -128");
    { GLbyte v[3] = {127, 64, -1}; glSecondaryColor3bv(v); report_sc("3bv 127 64 -1"); }
    glSecondaryColor3s(1, 16384, -32768); report_sc("3s 1 16384 -32768");
    { GLshort v[3] = {32767, 0, -2}; glSecondaryColor3sv(v); report_sc("3sv 32767 0 -2"); }
    glSecondaryColor3i(1, 1 << 30, -2147483647 - 1); report_sc("3i 1 2^30 INT_MIN");
    { GLint v[3] = {2147483647, 0, -5}; glSecondaryColor3iv(v); report_sc("3iv INT_MAX 0 -5"); }
    glSecondaryColor3f(2, -1, 0.5f); report_sc("3f 2 -1 0.5");
    { GLfloat v[3] = {0.25f, 0.5f, 0.75f}; glSecondaryColor3fv(v); report_sc("3fv"); }
    glSecondaryColor3d(0.1, 0.2, 0.3); report_sc("3d");
    { GLdouble v[3] = {-0.5, 1.5, 0}; glSecondaryColor3dv(v); report_sc("3dv"); }
    glSecondaryColor3ub(1, 128, 255); report_sc("3ub 1 128 255");
    { GLubyte v[3] = {0, 51, 204}; glSecondaryColor3ubv(v); report_sc("3ubv 0 51 204"); }
    glSecondaryColor3us(1, 32768, 65535); report_sc("3us 1 32768 65535");
    { GLushort v[3] = {0, 13107, 52428}; glSecondaryColor3usv(v); report_sc("3usv"); }
    glSecondaryColor3ui(1, 2147483648u, 4294967295u); report_sc("3ui 1 2^31 UINT_MAX");
    { GLuint v[3] = {0, 1073741824u, 3221225472u}; glSecondaryColor3uiv(v); report_sc("3uiv"); }
    glGetIntegerv(GL_CURRENT_SECONDARY_COLOR, iv); report_i("3uiv as int", iv, 4);
    glSecondaryColor3f(0.1f, 0.2f, 0.3f);
    glPushAttrib(GL_CURRENT_BIT);
    glSecondaryColor3f(0.9f, 0.8f, 0.7f);
    glPopAttrib();
    report_sc("after glPopAttrib(CURRENT_BIT)");
    glBegin(GL_POINTS); glSecondaryColor3f(0.4f, 0.4f, 0.4f); glEnd(); report_error("glSecondaryColor inside Begin/End");
    report_sc("after Begin/End");

    /* ---- image ---- */
    glClearColor(0.05f, 0.05f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.2f, 0.25f, 0.3f);

    conf_tile(0, 0, 4, 2);
    glEnable(GL_COLOR_SUM);
    glSecondaryColor3f(0.5f, 0, 0.25f);
    glBegin(GL_QUADS); quad_vertices(); glEnd();

    conf_tile(1, 0, 4, 2);
    glBegin(GL_QUADS);
    glSecondaryColor3f(0.6f, 0, 0); glVertex2f(-0.8f, -0.8f);
    glSecondaryColor3f(0, 0.6f, 0); glVertex2f(0.8f, -0.8f);
    glSecondaryColor3f(0, 0, 0.6f); glVertex2f(0.8f, 0.8f);
    glSecondaryColor3f(0.6f, 0.6f, 0); glVertex2f(-0.8f, 0.8f);
    glEnd();

    conf_tile(2, 0, 4, 2);
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    glSecondaryColor3f(0.6f, 0, 0); glVertex2f(-0.8f, -0.8f);
    glSecondaryColor3f(0, 0.6f, 0); glVertex2f(0.8f, -0.8f);
    glSecondaryColor3f(0, 0, 0.6f); glVertex2f(0.8f, 0.8f);
    glSecondaryColor3ub(200, 100, 0); glVertex2f(-0.8f, -0.8f);
    glSecondaryColor3ub(0, 100, 200); glVertex2f(0.8f, 0.8f);
    glSecondaryColor3ub(100, 0, 200); glVertex2f(-0.8f, 0.8f);
    glEnd();
    glShadeModel(GL_SMOOTH);

    conf_tile(3, 0, 4, 2);
    glDisable(GL_COLOR_SUM);
    glSecondaryColor3f(0.7f, 0.7f, 0);
    glBegin(GL_QUADS); quad_vertices(); glEnd();
    glEnable(GL_COLOR_SUM);

    conf_tile(0, 1, 4, 2);
    {
        GLfloat lp[] = {0.3f, 0.4f, 1, 0}, spec[] = {0.6f, 0.6f, 0.6f, 1};
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glLightfv(GL_LIGHT0, GL_POSITION, lp);
        glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
        glMaterialf(GL_FRONT, GL_SHININESS, 8);
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
        glSecondaryColor3f(0, 0, 1);
        glNormal3f(0, 0, 1);
        glBegin(GL_QUADS); quad_vertices(); glEnd();
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
        glDisable(GL_LIGHTING);
    }

    conf_tile(1, 1, 4, 2);
    {
        static const GLfloat p[4][2] = {{-0.8f, -0.8f}, {0.8f, -0.8f}, {-0.8f, 0.8f}, {0.8f, 0.8f}};
        static const GLubyte sc[4][4] = {{255, 0, 0, 9}, {0, 255, 0, 9}, {0, 0, 255, 9}, {128, 128, 128, 9}};
        glVertexPointer(2, GL_FLOAT, 0, p);
        glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, 4, sc);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }

    conf_tile(2, 1, 4, 2);
    {
        static const GLfloat p[5][2] = {{-0.8f, -0.8f}, {0.8f, -0.8f}, {0.8f, 0.8f}, {-0.8f, 0.8f}, {0, 0}};
        static const GLfloat sc[5][4] = {{0.5f, 0, 0, 0}, {0, 0.5f, 0, 0}, {0, 0, 0.5f, 0}, {0.5f, 0.5f, 0, 0}, {0.7f, 0.7f, 0.7f, 0}};
        static const GLushort idx[6] = {0, 1, 4, 2, 3, 4};
        glVertexPointer(2, GL_FLOAT, 0, p);
        glSecondaryColorPointer(4, GL_FLOAT, 0, sc);
        glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, idx);
        glBegin(GL_TRIANGLES);
        glArrayElement(1); glArrayElement(2); glArrayElement(4);
        glEnd();
        glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
        glDisableClientState(GL_VERTEX_ARRAY);
        report_sc("after glArrayElement");
    }

    conf_tile(3, 1, 4, 2);
    {
        GLuint list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        glBegin(GL_TRIANGLES);
        glSecondaryColor3f(2, -1, 0.5f); glVertex2f(-0.8f, -0.8f);
        glVertex2f(0.8f, -0.8f);
        glSecondaryColor3f(0, 0.3f, 0); glVertex2f(0.8f, 0.8f);
        glEnd();
        glEndList();
        report_sc("after compiling");
        glSecondaryColor3f(0, 0, 0.8f);
        glBegin(GL_TRIANGLES);
        glVertex2f(-0.8f, -0.8f); glVertex2f(0.8f, 0.8f); glVertex2f(-0.8f, 0.8f);
        glEnd();
        glCallList(list);
        report_sc("after glCallList");
    }
    glDisable(GL_COLOR_SUM);
    conf_check_errors("drawing");
    finish_and_write(conf_outdir, "secondary_color");

    /* ---- array state ---- */
    GLint v;
    GLvoid *ptr;
    glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_SIZE, &v); report("SECONDARY_COLOR_ARRAY_SIZE", "%d", v);
    glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_TYPE, &v); report("SECONDARY_COLOR_ARRAY_TYPE", "0x%x", v);
    glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_STRIDE, &v); report("SECONDARY_COLOR_ARRAY_STRIDE", "%d", v);
    GLboolean b; glGetBooleanv(GL_SECONDARY_COLOR_ARRAY, &b); report_b("SECONDARY_COLOR_ARRAY", &b, 1);
    static const GLshort data[12] = {0};
    glSecondaryColorPointer(3, GL_SHORT, 12, data); report_error("pointer 3 SHORT 12");
    glGetPointerv(GL_SECONDARY_COLOR_ARRAY_POINTER, &ptr); report("pointer is data", "%d", ptr == (GLvoid *)data);
    glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_SIZE, &v); report("size after 3 SHORT 12", "%d", v);
    glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_TYPE, &v); report("type after 3 SHORT 12", "0x%x", v);
    glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_STRIDE, &v); report("stride after 3 SHORT 12", "%d", v);
    glSecondaryColorPointer(2, GL_FLOAT, 0, data); report_error("pointer size 2");
    glSecondaryColorPointer(5, GL_FLOAT, 0, data); report_error("pointer size 5");
    glSecondaryColorPointer(3, 0x1234, 0, data); report_error("pointer bad type");
    glSecondaryColorPointer(3, GL_FLOAT, -1, data); report_error("pointer stride -1");
    static const GLenum types[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE};
    char key[64];
    for (unsigned i = 0; i < sizeof types / sizeof types[0]; i++) {
        glSecondaryColorPointer(3, types[i], 0, data);
        snprintf(key, sizeof key, "pointer type 0x%x", types[i]); report_error(key);
    }
    glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_SIZE, &v); report("size after errors", "%d", v);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY); report_error("glEnableClientState");
    report("glIsEnabled", "%d", glIsEnabled(GL_SECONDARY_COLOR_ARRAY));
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
    glSecondaryColorPointer(4, GL_UNSIGNED_BYTE, 8, data);
    glPopClientAttrib();
    report("glIsEnabled after pop", "%d", glIsEnabled(GL_SECONDARY_COLOR_ARRAY));
    glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_SIZE, &v); report("size after pop", "%d", v);
    glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_STRIDE, &v); report("stride after pop", "%d", v);
    glBegin(GL_POINTS); glSecondaryColorPointer(3, GL_FLOAT, 0, data); glEnd(); report_error("pointer inside Begin/End");
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
    report_errors_drain("end");
    report_close();
    return 0;
}
