/* glFrustum / glOrtho / glRotate / glTranslate / glScale / gluPerspective / gluLookAt,
 * read back with glGetFloatv(GL_MODELVIEW_MATRIX). */
#include "probe.h"
#include <GL/glu.h>
#include <math.h>

static void matrix(const char *label)
{
   float m[16];
   fill_f(m, 16);
   glGetFloatv(GL_MODELVIEW_MATRIX, m);
   floats(label, m, 16);
}

static const float base[16] = { 0.3f, -1.1f, 0.7f, 0.01f, 2.2f, 0.4f, -0.9f, 0.02f,
                                -0.6f, 1.3f, 0.25f, -0.03f, 4.1f, -3.7f, 2.9f, 1.1f };

/* Each builder is applied to the identity and to `base`. */
#define ON_BOTH(label, call)                          \
   do {                                               \
      glLoadIdentity();                               \
      call;                                           \
      step(label " on identity");                     \
      matrix(label " on identity");                   \
      glLoadMatrixf(base);                            \
      call;                                           \
      step(label " on base");                         \
      matrix(label " on base");                       \
   } while (0)

int main(void)
{
   probe_init();
   glMatrixMode(GL_MODELVIEW);

   ON_BOTH("Translatef 1.5 -2.25 3.1", glTranslatef(1.5f, -2.25f, 3.1f));
   ON_BOTH("Translated 0.1 0.2 0.3", glTranslated(0.1, 0.2, 0.3));
   ON_BOTH("Scalef 2 3 -4", glScalef(2.0f, 3.0f, -4.0f));
   ON_BOTH("Scalef 0.7 0.7 0.7", glScalef(0.7f, 0.7f, 0.7f));

   ON_BOTH("Rotatef 30 0 0 1", glRotatef(30.0f, 0.0f, 0.0f, 1.0f));
   ON_BOTH("Rotatef 30 0 0 -2", glRotatef(30.0f, 0.0f, 0.0f, -2.0f));
   ON_BOTH("Rotatef -60 0 1 0", glRotatef(-60.0f, 0.0f, 1.0f, 0.0f));
   ON_BOTH("Rotatef 90 1 0 0", glRotatef(90.0f, 1.0f, 0.0f, 0.0f));
   ON_BOTH("Rotatef 45 1 1 1", glRotatef(45.0f, 1.0f, 1.0f, 1.0f));
   ON_BOTH("Rotatef 33.3 0.2 -0.7 1.9", glRotatef(33.3f, 0.2f, -0.7f, 1.9f));
   ON_BOTH("Rotatef 720 0 0 1", glRotatef(720.0f, 0.0f, 0.0f, 1.0f));
   ON_BOTH("Rotatef 0.001 3 4 5", glRotatef(0.001f, 3.0f, 4.0f, 5.0f));
   ON_BOTH("Rotatef 10 0 0 0", glRotatef(10.0f, 0.0f, 0.0f, 0.0f));
   ON_BOTH("Rotatef 10 0.00005 0 0.00005", glRotatef(10.0f, 0.00005f, 0.0f, 0.00005f));
   ON_BOTH("Rotatef 10 0.0001 0 0.0001", glRotatef(10.0f, 0.0001f, 0.0f, 0.0001f));
   ON_BOTH("Rotatef 0 1 2 3", glRotatef(0.0f, 1.0f, 2.0f, 3.0f));
   ON_BOTH("Rotated 123.456 -1 0.5 0.25", glRotated(123.456, -1.0, 0.5, 0.25));

   ON_BOTH("Frustum -1 1 -1 1 1 10", glFrustum(-1, 1, -1, 1, 1, 10));
   ON_BOTH("Frustum -0.3 0.7 -0.2 0.5 0.5 100", glFrustum(-0.3, 0.7, -0.2, 0.5, 0.5, 100));
   ON_BOTH("Frustum 1 -1 1 -1 2 1", glFrustum(1, -1, 1, -1, 2, 1));
   ON_BOTH("Frustum near 0", glFrustum(-1, 1, -1, 1, 0, 10));
   ON_BOTH("Frustum near -1", glFrustum(-1, 1, -1, 1, -1, 10));
   ON_BOTH("Frustum far 0", glFrustum(-1, 1, -1, 1, 1, 0));
   ON_BOTH("Frustum left=right", glFrustum(1, 1, -1, 1, 1, 10));
   ON_BOTH("Frustum bottom=top", glFrustum(-1, 1, 2, 2, 1, 10));
   ON_BOTH("Frustum near=far", glFrustum(-1, 1, -1, 1, 3, 3));
   ON_BOTH("Frustum near 1e-50", glFrustum(-1, 1, -1, 1, 1e-50, 10));
   ON_BOTH("Frustum left=right as floats", glFrustum(1, 1 + 1e-12, -1, 1, 1, 10));
   ON_BOTH("Frustum near=far as floats", glFrustum(-1, 1, -1, 1, 3, 3 + 1e-12));

   ON_BOTH("Ortho -1 1 -1 1 -1 1", glOrtho(-1, 1, -1, 1, -1, 1));
   ON_BOTH("Ortho 0 640 0 480 -1 1", glOrtho(0, 640, 0, 480, -1, 1));
   ON_BOTH("Ortho -2.5 3.5 -1 7 0.1 50", glOrtho(-2.5, 3.5, -1, 7, 0.1, 50));
   ON_BOTH("Ortho near -5 far -10", glOrtho(-1, 1, -1, 1, -5, -10));
   ON_BOTH("Ortho left=right", glOrtho(2, 2, -1, 1, -1, 1));
   ON_BOTH("Ortho bottom=top", glOrtho(-1, 1, 0, 0, -1, 1));
   ON_BOTH("Ortho near=far", glOrtho(-1, 1, -1, 1, 1, 1));
   ON_BOTH("Ortho bottom=top as floats", glOrtho(-1, 1, 0.5, 0.5 + 1e-12, -1, 1));

   ON_BOTH("gluPerspective 45 4/3 0.1 100", gluPerspective(45.0, 4.0 / 3.0, 0.1, 100.0));
   ON_BOTH("gluPerspective 60 1 1 10", gluPerspective(60.0, 1.0, 1.0, 10.0));
   ON_BOTH("gluPerspective 33.3 1.6 0.01 1000", gluPerspective(33.3, 1.6, 0.01, 1000.0));
   ON_BOTH("gluPerspective near=far", gluPerspective(30.0, 1.6, 2.0, 2.0));
   ON_BOTH("gluPerspective fovy 0", gluPerspective(0.0, 1.0, 1.0, 10.0));
   ON_BOTH("gluPerspective aspect 0", gluPerspective(45.0, 0.0, 1.0, 10.0));

   ON_BOTH("gluLookAt 0 0 5 0 0 0 0 1 0", gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0));
   ON_BOTH("gluLookAt 1 2 3 -1 0.5 2 0 0 1", gluLookAt(1, 2, 3, -1, 0.5, 2, 0, 0, 1));
   ON_BOTH("gluLookAt 3 3 3 0 0 0 0 1 0", gluLookAt(3, 3, 3, 0, 0, 0, 0, 1, 0));
   ON_BOTH("gluLookAt 0.1 -7.3 2.2 4 5 -6 0.3 0.9 -0.1", gluLookAt(0.1, -7.3, 2.2, 4, 5, -6, 0.3, 0.9, -0.1));
   ON_BOTH("gluLookAt eye=center", gluLookAt(1, 1, 1, 1, 1, 1, 0, 1, 0));
   ON_BOTH("gluLookAt up parallel", gluLookAt(0, 0, 5, 0, 0, 0, 0, 0, 1));

   /* A typical program's sequence. */
   glLoadIdentity();
   glFrustum(-0.5, 0.5, -0.375, 0.375, 1.0, 50.0);
   glTranslatef(0.0f, 0.0f, -6.0f);
   glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
   glRotatef(35.0f, 0.0f, 1.0f, 0.0f);
   glScalef(1.5f, 1.5f, 1.5f);
   step("sequence");
   matrix("sequence");
   return 0;
}
