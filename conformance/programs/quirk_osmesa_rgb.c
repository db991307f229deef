/* quirk_osmesa_rgb.c — an OSMESA_RGB (3 bytes per pixel) context.
 * Mesa 22.3.6 llvmpipe (found while writing this suite): glClear fills an OSMESA_RGB buffer correctly, but
 * primitives land in it with a wrong pixel layout (a full-buffer blue glRectf gives the bytes
 * "0 0 255 0 0 255 255 255 0 0 255 0 ..." instead of "0 0 255" repeated). A correct implementation therefore
 * differs from Mesa here; kept separate so it can be listed in expected-differences.txt.
 * 96x64 RGB buffer; image rgb: clear (0.1,0.1,0.1), red glRectf(-1,-1,1,-0.7) at the bottom, a smooth triangle
 * (-0.8,-0.5) (0.9,-0.2) (-0.3,0.9) with colours (0.2,0.9,0.4), (0.9,0.4,0.2), (0.4,0.2,0.9); ortho (-1,1)^2.
 * quirk_osmesa_rgb.txt: OSMESA_FORMAT, GL_ALPHA_BITS, first 4 pixels of the bottom row after clear only. */
#include "../common.h"

int main(int argc, char **argv)
{
    conf_init(argc, argv);
    report_open("quirk_osmesa_rgb");
    const int W = 96, H = 64;
    OSMesaContext C = OSMesaCreateContextExt(OSMESA_RGB, 24, 0, 0, NULL);
    report("create RGB context", "%d", C != NULL);
    if (!C) return 1;
    unsigned char *buf = calloc((size_t)W * H, 3);
    if (!conf_make_current_fmt(C, buf, OSMESA_RGB, W, H)) return 1;
    GLint v;
    OSMesaGetIntegerv(OSMESA_FORMAT, &v); report("OSMESA_FORMAT", "0x%x", v);
    glGetIntegerv(GL_ALPHA_BITS, &v); report("GL_ALPHA_BITS", "%d", v);
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    report("after clear: first 4 pixels", "%d %d %d %d %d %d %d %d %d %d %d %d", buf[0], buf[1], buf[2], buf[3],
           buf[4], buf[5], buf[6], buf[7], buf[8], buf[9], buf[10], buf[11]);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glColor3f(1, 0, 0);
    glRectf(-1, -1, 1, -0.7f);
    glBegin(GL_TRIANGLES);
    glColor3f(0.2f, 0.9f, 0.4f); glVertex2f(-0.8f, -0.5f);
    glColor3f(0.9f, 0.4f, 0.2f); glVertex2f(0.9f, -0.2f);
    glColor3f(0.4f, 0.2f, 0.9f); glVertex2f(-0.3f, 0.9f);
    glEnd();
    report_errors_drain("errors at end");
    finish_and_write(conf_outdir, "rgb");
    return 0;
}
