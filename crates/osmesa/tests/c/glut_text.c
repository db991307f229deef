/* glut_text.c — text the way GL 1.x programs draw labels: glRasterPos and freeglut's
 * glutBitmapCharacter (which sets the unpack modes, calls glBitmap per glyph and advances the
 * raster position), in two fonts, at a fractional position and at a lit raster position, into
 * a 200x60 RGBA buffer. Prints an FNV-1a hash of the image, the number of non-black pixels and
 * the GL error. Run under an X server (glutInit needs one); built by tests/glut_text.rs. */
#include <GL/osmesa.h>
#include <GL/glut.h>
#include <stdio.h>

static unsigned char buf[200 * 60 * 4];

static void text(void *font, const char *s)
{
    for (const char *p = s; *p; p++) glutBitmapCharacter(font, *p);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 200, 60)) return 1;
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 200, 0, 60, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glColor3f(1, 0.8f, 0.2f);
    glRasterPos2f(5.3f, 40.7f);
    text(GLUT_BITMAP_HELVETICA_18, "Shininess = 50.0");
    glRasterPos2i(5, 22);
    text(GLUT_BITMAP_9_BY_15, "spot cutoff 30");
    /* A lit label: the raster colour is the lit colour of the current normal. */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glNormal3f(0.3f, 0.4f, 0.87f);
    glRasterPos2i(5, 4);
    text(GLUT_BITMAP_TIMES_ROMAN_10, "LIGHT0 (1, 1, 1, 0)");
    glFinish();
    unsigned long long h = 1469598103934665603ULL;
    int lit = 0;
    for (int i = 0; i < (int)sizeof buf; i++) {
        h = (h ^ buf[i]) * 1099511628211ULL;
        if (i % 4 == 0 && (buf[i] | buf[i + 1] | buf[i + 2])) lit++;
    }
    printf("hash %016llx lit %d error 0x%x\n", h, lit, glGetError());
    OSMesaDestroyContext(c);
    return 0;
}
