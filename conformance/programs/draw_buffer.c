/* draw_buffer.c — glDrawBuffer / glReadBuffer on the single-buffered OSMesa framebuffer.
 * 128x32 image, 4 tiles of 32x32, identity matrices, depth test on (LESS), whole buffer cleared once with FRONT.
 * Then: a scissored clear (tile 3) with DRAW_BUFFER NONE (writes nothing); tile 0 a green rect with FRONT_LEFT;
 * tile 1 four rects nested with BACK, FRONT_AND_BACK, LEFT, BACK_LEFT (all land in the one buffer); tile 2 a near
 * quad (z -0.5) over the left half with NONE (writes depth only), then a far quad (z 0) over the tile with FRONT
 * (shows only on the right half); tile 3 glColorMask(1,0,1,1), NONE, FRONT, a white rect (magenta: the mask survives).
 * No clear follows a draw with NONE: Mesa 22.3.6 then loses the next draw (not tested here).
 * draw_buffer.txt: initial values, the error and value for every name (draw and read), Begin/End, display lists
 * (compiled, errors at call time), glPush/PopAttrib (COLOR_BUFFER_BIT / PIXEL_MODE_BIT), glReadPixels with NONE
 * and BACK, glGet of COLOR_WRITEMASK while NONE. */
#include "../common.h"

static void rect(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z); glVertex3f(x1, y0, z); glVertex3f(x1, y1, z); glVertex3f(x0, y1, z);
    glEnd();
}

static void report_enum(const char *key, GLenum pname)
{
    GLint v;
    glGetIntegerv(pname, &v);
    report(key, "0x%x", v);
}

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 128, 32);
    report_open("draw_buffer");
    report_enum("initial DRAW_BUFFER", GL_DRAW_BUFFER);
    report_enum("initial READ_BUFFER", GL_READ_BUFFER);
    GLboolean db;
    glGetBooleanv(GL_DOUBLEBUFFER, &db); report_b("DOUBLEBUFFER", &db, 1);
    GLint aux; glGetIntegerv(GL_AUX_BUFFERS, &aux); report_i("AUX_BUFFERS", &aux, 1);

    static const GLenum names[] = {
        GL_NONE, GL_FRONT_LEFT, GL_FRONT_RIGHT, GL_BACK_LEFT, GL_BACK_RIGHT, GL_FRONT, GL_BACK, GL_LEFT, GL_RIGHT,
        GL_FRONT_AND_BACK, GL_AUX0, GL_AUX3, 0x40D, 0x3FF, 0x8CE0, 0x8CFF, 0x8D00, GL_TEXTURE_2D, 0x1234,
    };
    char key[96];
    for (unsigned i = 0; i < sizeof names / sizeof names[0]; i++) {
        glDrawBuffer(GL_FRONT_AND_BACK);
        glDrawBuffer(names[i]);
        snprintf(key, sizeof key, "glDrawBuffer(0x%x)", names[i]); report_error(key);
        snprintf(key, sizeof key, "DRAW_BUFFER after glDrawBuffer(0x%x)", names[i]); report_enum(key, GL_DRAW_BUFFER);
        glReadBuffer(GL_FRONT_AND_BACK);
        glReadBuffer(names[i]);
        snprintf(key, sizeof key, "glReadBuffer(0x%x)", names[i]); report_error(key);
        snprintf(key, sizeof key, "READ_BUFFER after glReadBuffer(0x%x)", names[i]); report_enum(key, GL_READ_BUFFER);
    }
    glDrawBuffer(GL_FRONT);
    glReadBuffer(GL_FRONT);
    glBegin(GL_POINTS); glDrawBuffer(GL_BACK); glEnd(); report_error("glDrawBuffer inside Begin/End");
    glBegin(GL_POINTS); glReadBuffer(GL_BACK); glEnd(); report_error("glReadBuffer inside Begin/End");
    report_enum("DRAW_BUFFER after Begin/End misuse", GL_DRAW_BUFFER);
    GLfloat f; glGetFloatv(GL_READ_BUFFER, &f); report_f("READ_BUFFER as float", &f, 1);

    /* ---- image ---- */
    glClearColor(0.1f, 0.1f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDrawBuffer(GL_NONE);
    glClearColor(1, 0, 0, 1);
    glEnable(GL_SCISSOR_TEST); glScissor(96, 0, 32, 32); glClear(GL_COLOR_BUFFER_BIT); glDisable(GL_SCISSOR_TEST);
    glClearColor(0.1f, 0.1f, 0.2f, 1);

    conf_tile(0, 0, 4, 1);
    glDrawBuffer(GL_FRONT_LEFT);
    glColor3f(0, 1, 0); rect(-0.8f, -0.8f, 0.8f, 0.8f, 0);

    conf_tile(1, 0, 4, 1);
    glDrawBuffer(GL_BACK); glColor3f(1, 0.5f, 0); rect(-0.9f, -0.9f, 0.9f, 0.9f, 0.8f);
    glDrawBuffer(GL_FRONT_AND_BACK); glColor3f(0, 0.5f, 1); rect(-0.7f, -0.7f, 0.7f, 0.7f, 0.6f);
    glDrawBuffer(GL_LEFT); glColor3f(1, 1, 0); rect(-0.5f, -0.5f, 0.5f, 0.5f, 0.4f);
    glDrawBuffer(GL_BACK_LEFT); glColor3f(1, 0, 1); rect(-0.3f, -0.3f, 0.3f, 0.3f, 0.2f);

    conf_tile(2, 0, 4, 1);
    glDrawBuffer(GL_NONE); glColor3f(1, 0, 0); rect(-1, -1, 0, 1, -0.5f);
    glDrawBuffer(GL_FRONT); glColor3f(0, 1, 1); rect(-0.9f, -0.9f, 0.9f, 0.9f, 0);

    conf_tile(3, 0, 4, 1);
    glColorMask(1, 0, 1, 1);
    glDrawBuffer(GL_NONE);
    GLboolean m[4]; glGetBooleanv(GL_COLOR_WRITEMASK, m); report_b("COLOR_WRITEMASK while NONE", m, 4);
    glDrawBuffer(GL_FRONT);
    glColor3f(1, 1, 1); rect(-0.6f, -0.6f, 0.6f, 0.6f, 0);
    glColorMask(1, 1, 1, 1);
    glDisable(GL_DEPTH_TEST);
    conf_check_errors("drawing");
    finish_and_write(conf_outdir, "draw_buffer");

    /* ---- glReadPixels ---- */
    GLubyte px[4] = {7, 7, 7, 7};
    glReadBuffer(GL_NONE);
    glReadPixels(40, 16, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); report_error("glReadPixels RGBA with NONE");
    report("pixel after read with NONE", "%d %d %d %d", px[0], px[1], px[2], px[3]);
    glReadPixels(40, 16, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, px); report_error("glReadPixels 0x0 with NONE");
    glReadPixels(40, 16, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); report_error("glReadPixels width -1 with NONE");
    glReadPixels(40, 16, 1, 1, GL_RGBA, 0x1234, px); report_error("glReadPixels bad type with NONE");
    glReadPixels(40, 16, 1, 1, 0x1234, GL_UNSIGNED_BYTE, px); report_error("glReadPixels bad format with NONE");
    glReadPixels(40, 16, 1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, px); report_error("glReadPixels LUMINANCE with NONE");
    GLfloat d = -1;
    glReadPixels(70, 16, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &d); report_error("glReadPixels DEPTH with NONE");
    report("depth written while drawing with NONE", "%.6f", d);
    glReadBuffer(GL_BACK);
    glReadPixels(40, 16, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); report_error("glReadPixels with BACK");
    report("pixel read with BACK", "%d %d %d %d", px[0], px[1], px[2], px[3]);
    glReadBuffer(GL_FRONT);

    /* ---- display lists ---- */
    GLuint list = glGenLists(2);
    glNewList(list, GL_COMPILE);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_LEFT);
    glEndList();
    report_error("compiling glDrawBuffer/glReadBuffer");
    report_enum("DRAW_BUFFER after compiling", GL_DRAW_BUFFER);
    report_enum("READ_BUFFER after compiling", GL_READ_BUFFER);
    glCallList(list);
    report_enum("DRAW_BUFFER after glCallList", GL_DRAW_BUFFER);
    report_enum("READ_BUFFER after glCallList", GL_READ_BUFFER);
    glNewList(list + 1, GL_COMPILE);
    glDrawBuffer(0x1234);
    glReadBuffer(GL_AUX0);
    glEndList();
    report_error("compiling bad glDrawBuffer/glReadBuffer");
    glCallList(list + 1);
    report_errors_drain("glCallList of the bad list");
    glNewList(list, GL_COMPILE_AND_EXECUTE);
    glDrawBuffer(GL_BACK);
    glEndList();
    report_enum("DRAW_BUFFER after COMPILE_AND_EXECUTE", GL_DRAW_BUFFER);

    /* ---- attribute stack ---- */
    glDrawBuffer(GL_FRONT_LEFT);
    glReadBuffer(GL_FRONT_LEFT);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glDrawBuffer(GL_NONE); glReadBuffer(GL_LEFT);
    glPopAttrib();
    report_enum("DRAW_BUFFER after pop COLOR_BUFFER_BIT", GL_DRAW_BUFFER);
    report_enum("READ_BUFFER after pop COLOR_BUFFER_BIT", GL_READ_BUFFER);
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glDrawBuffer(GL_BACK); glReadBuffer(GL_BACK_LEFT);
    glPopAttrib();
    report_enum("DRAW_BUFFER after pop PIXEL_MODE_BIT", GL_DRAW_BUFFER);
    report_enum("READ_BUFFER after pop PIXEL_MODE_BIT", GL_READ_BUFFER);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glDrawBuffer(GL_NONE); glReadBuffer(GL_NONE);
    glPopAttrib();
    report_enum("DRAW_BUFFER after pop ALL_ATTRIB_BITS", GL_DRAW_BUFFER);
    report_enum("READ_BUFFER after pop ALL_ATTRIB_BITS", GL_READ_BUFFER);
    report_errors_drain("end");
    report_close();
    return 0;
}
