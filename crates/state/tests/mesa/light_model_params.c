/* glLightModel and the glGet queries of its state. */
#include "probe.h"
#include <limits.h>
#include <math.h>

static const GLenum model_pnames[] = {
   GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_LOCAL_VIEWER, GL_LIGHT_MODEL_TWO_SIDE, GL_LIGHT_MODEL_COLOR_CONTROL,
};

static void get_all(const char *what)
{
   char label[128];
   for (unsigned p = 0; p < 4; p++) {
      float f[4];
      int i[4];
      fill_f(f, 4);
      glGetFloatv(model_pnames[p], f);
      snprintf(label, sizeof label, "%s pname=0x%04x GetFloatv", what, model_pnames[p]);
      floats(label, f, 4);
      fill_i(i, 4);
      glGetIntegerv(model_pnames[p], i);
      snprintf(label, sizeof label, "%s pname=0x%04x GetIntegerv", what, model_pnames[p]);
      ints(label, i, 4);
   }
}

static void fv(GLenum pname, float a, float b, float c, float d)
{
   char label[160];
   float v[4] = { a, b, c, d };
   glLightModelfv(pname, v);
   snprintf(label, sizeof label, "LightModelfv pname=0x%04x %08x %08x %08x %08x", pname, probe_bits(a), probe_bits(b),
            probe_bits(c), probe_bits(d));
   step(label);
   get_all(label);
}

static void iv(GLenum pname, int a, int b, int c, int d)
{
   char label[160];
   int v[4] = { a, b, c, d };
   glLightModeliv(pname, v);
   snprintf(label, sizeof label, "LightModeliv pname=0x%04x %d %d %d %d", pname, a, b, c, d);
   step(label);
   get_all(label);
}

static void f1(GLenum pname, float a)
{
   char label[160];
   glLightModelf(pname, a);
   snprintf(label, sizeof label, "LightModelf pname=0x%04x %08x", pname, probe_bits(a));
   step(label);
   get_all(label);
}

static void i1(GLenum pname, int a)
{
   char label[160];
   glLightModeli(pname, a);
   snprintf(label, sizeof label, "LightModeli pname=0x%04x %d", pname, a);
   step(label);
   get_all(label);
}

int main(void)
{
   probe_init();
   get_all("default");

   fv(GL_LIGHT_MODEL_AMBIENT, 0.1f, 0.5f, -0.25f, 2.0f);
   fv(GL_LIGHT_MODEL_LOCAL_VIEWER, 0.5f, 0, 0, 0);
   fv(GL_LIGHT_MODEL_LOCAL_VIEWER, -0.0f, 0, 0, 0);
   fv(GL_LIGHT_MODEL_LOCAL_VIEWER, NAN, 0, 0, 0);
   fv(GL_LIGHT_MODEL_TWO_SIDE, -3.0f, 0, 0, 0);
   fv(GL_LIGHT_MODEL_TWO_SIDE, 0.0f, 0, 0, 0);
   fv(GL_LIGHT_MODEL_COLOR_CONTROL, (float)GL_SEPARATE_SPECULAR_COLOR, 0, 0, 0);
   fv(GL_LIGHT_MODEL_COLOR_CONTROL, (float)GL_SEPARATE_SPECULAR_COLOR + 0.5f, 0, 0, 0);
   fv(GL_LIGHT_MODEL_COLOR_CONTROL, 0.0f, 0, 0, 0);
   fv(GL_LIGHT_MODEL_COLOR_CONTROL, (float)GL_SINGLE_COLOR, 0, 0, 0);
   fv(GL_POSITION, 1, 1, 1, 1);
   fv(GL_LIGHTING, 1, 1, 1, 1);

   iv(GL_LIGHT_MODEL_AMBIENT, INT_MAX, INT_MIN, 1073741824, -1);
   iv(GL_LIGHT_MODEL_TWO_SIDE, 7, 0, 0, 0);
   iv(GL_LIGHT_MODEL_LOCAL_VIEWER, -1, 0, 0, 0);
   iv(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR, 0, 0, 0);
   iv(GL_LIGHT_MODEL_COLOR_CONTROL, GL_AMBIENT, 0, 0, 0);
   iv(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR, 0, 0, 0);
   iv(GL_POSITION, 1, 1, 1, 1);

   /* Scalar calls: the spec says AMBIENT is INVALID_ENUM here. */
   f1(GL_LIGHT_MODEL_AMBIENT, 0.5f);
   i1(GL_LIGHT_MODEL_AMBIENT, INT_MAX);
   f1(GL_LIGHT_MODEL_TWO_SIDE, 1.0f);
   i1(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
   i1(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
   f1(GL_LIGHT_MODEL_COLOR_CONTROL, 3.0f);
   f1(GL_SPOT_CUTOFF, 3.0f);
   fv(GL_LIGHT_MODEL_AMBIENT, 0.75f, 1e-10f, 1.5f, NAN);
   /* Mesa skips a value equal to the stored one: -0 over +0 keeps +0. */
   fv(GL_LIGHT_MODEL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
   fv(GL_LIGHT_MODEL_AMBIENT, -0.0f, -0.0f, -0.0f, 1.0f);
   fv(GL_LIGHT_MODEL_AMBIENT, -0.0f, 0.25f, -0.0f, 1.0f);
   return 0;
}
