/* glLight / glGetLight: defaults, errors, ranges, conversions, modelview transforms. */
#include "probe.h"
#include <limits.h>
#include <math.h>

static const GLenum light_pnames[] = {
   GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION, GL_SPOT_EXPONENT,
   GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION,
};
#define N_PNAMES (sizeof light_pnames / sizeof light_pnames[0])

static void get_all(const char *what, GLenum light)
{
   char label[96];
   for (unsigned p = 0; p < N_PNAMES; p++) {
      float f[4];
      int i[4];
      fill_f(f, 4);
      glGetLightfv(light, light_pnames[p], f);
      snprintf(label, sizeof label, "%s light%d pname=0x%04x fv", what, (int)(light - GL_LIGHT0), light_pnames[p]);
      floats(label, f, 4);
      fill_i(i, 4);
      glGetLightiv(light, light_pnames[p], i);
      snprintf(label, sizeof label, "%s light%d pname=0x%04x iv", what, (int)(light - GL_LIGHT0), light_pnames[p]);
      ints(label, i, 4);
   }
}

static void get_one(const char *what, GLenum light, GLenum pname)
{
   char label[128];
   float f[4];
   int i[4];
   fill_f(f, 4);
   glGetLightfv(light, pname, f);
   snprintf(label, sizeof label, "%s get fv", what);
   floats(label, f, 4);
   fill_i(i, 4);
   glGetLightiv(light, pname, i);
   snprintf(label, sizeof label, "%s get iv", what);
   ints(label, i, 4);
}

/* glLightfv of one scalar value, then read it back. */
static void scalar_fv(GLenum light, GLenum pname, float value)
{
   char label[128];
   float v[4] = { value, 0, 0, 0 };
   glLightfv(light, pname, v);
   snprintf(label, sizeof label, "Lightfv light%d pname=0x%04x %08x", (int)(light - GL_LIGHT0), pname, probe_bits(value));
   step(label);
   get_one(label, light, pname);
}

static void vector_fv(GLenum light, GLenum pname, float a, float b, float c, float d)
{
   char label[160];
   float v[4] = { a, b, c, d };
   glLightfv(light, pname, v);
   snprintf(label, sizeof label, "Lightfv light%d pname=0x%04x %08x %08x %08x %08x", (int)(light - GL_LIGHT0), pname,
            probe_bits(a), probe_bits(b), probe_bits(c), probe_bits(d));
   step(label);
   get_one(label, light, pname);
}

static void vector_iv(GLenum light, GLenum pname, int a, int b, int c, int d)
{
   char label[160];
   int v[4] = { a, b, c, d };
   glLightiv(light, pname, v);
   snprintf(label, sizeof label, "Lightiv light%d pname=0x%04x %d %d %d %d", (int)(light - GL_LIGHT0), pname, a, b, c, d);
   step(label);
   get_one(label, light, pname);
}

static void scalar_f(GLenum light, GLenum pname, float value)
{
   char label[128];
   glLightf(light, pname, value);
   snprintf(label, sizeof label, "Lightf light%d pname=0x%04x %08x", (int)(light - GL_LIGHT0), pname, probe_bits(value));
   step(label);
   get_one(label, light, pname);
}

static void scalar_i(GLenum light, GLenum pname, int value)
{
   char label[128];
   glLighti(light, pname, value);
   snprintf(label, sizeof label, "Lighti light%d pname=0x%04x %d", (int)(light - GL_LIGHT0), pname, value);
   step(label);
   get_one(label, light, pname);
}

static void load_modelview(const float *m, const char *name)
{
   char label[64];
   glMatrixMode(GL_MODELVIEW);
   glLoadMatrixf(m);
   snprintf(label, sizeof label, "LoadMatrixf %s", name);
   step(label);
}

int main(void)
{
   probe_init();
   const float nan = NAN, inf = INFINITY;

   for (GLenum l = GL_LIGHT0; l < GL_LIGHT0 + 8; l++) get_all("default", l);

   /* Light enum and pname errors. */
   {
      float v[4] = { 0.5f, 0.5f, 0.5f, 1 };
      glLightfv(GL_LIGHT0 + 8, GL_AMBIENT, v);
      step("Lightfv light8 AMBIENT");
      glLightfv(GL_LIGHT0 - 1, GL_AMBIENT, v);
      step("Lightfv light-1 AMBIENT");
      glLightfv(GL_LIGHT0, GL_SHININESS, v);
      step("Lightfv light0 SHININESS");
      glLightfv(GL_LIGHT0, GL_AMBIENT_AND_DIFFUSE, v);
      step("Lightfv light0 AMBIENT_AND_DIFFUSE");
      get_one("light8 AMBIENT", GL_LIGHT0 + 8, GL_AMBIENT);
      get_one("light0 SHININESS", GL_LIGHT0, GL_SHININESS);
      get_one("light0 EMISSION", GL_LIGHT0, GL_EMISSION);
   }

   /* Ranges (§2.14.2 / Table 2.10). */
   const float exponents[] = { -1.0f, -0.0f, 0.0f, 64.0f, 128.0f, 128.00001f, 129.0f, nan, inf, -inf, 10.5f };
   for (unsigned k = 0; k < sizeof exponents / sizeof exponents[0]; k++) scalar_fv(GL_LIGHT1, GL_SPOT_EXPONENT, exponents[k]);
   const float cutoffs[] = { -1.0f, -0.0f, 0.0f, 45.5f, 90.0f, 90.00001f, 91.0f, 179.99998f, 180.0f, 180.00002f, nan, inf, 30.0f };
   for (unsigned k = 0; k < sizeof cutoffs / sizeof cutoffs[0]; k++) scalar_fv(GL_LIGHT1, GL_SPOT_CUTOFF, cutoffs[k]);
   const float atts[] = { -1.0f, -1e-30f, -0.0f, 0.0f, 2.5f, inf, nan, -inf, 0.75f };
   for (unsigned k = 0; k < sizeof atts / sizeof atts[0]; k++) {
      scalar_fv(GL_LIGHT1, GL_CONSTANT_ATTENUATION, atts[k]);
      scalar_fv(GL_LIGHT1, GL_LINEAR_ATTENUATION, atts[k]);
      scalar_fv(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, atts[k]);
   }

   /* Colours: no clamping, any value. */
   vector_fv(GL_LIGHT2, GL_AMBIENT, 0.5f, 0.25f, -0.5f, 1.0f);
   vector_fv(GL_LIGHT2, GL_DIFFUSE, 2.0f, -2.0f, 1.5f, 1.0f);
   vector_fv(GL_LIGHT2, GL_SPECULAR, 0.2f, 0.1f, 0.7f, 0.3f);
   vector_fv(GL_LIGHT2, GL_AMBIENT, 1.0f, -1.0f, 0.999999f, nan);
   vector_fv(GL_LIGHT2, GL_DIFFUSE, 0.49999997f, 1e-10f, -1e-10f, 0.0f);
   /* Mesa skips a value equal to the stored one: -0 over +0 keeps +0. */
   vector_fv(GL_LIGHT2, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
   vector_fv(GL_LIGHT2, GL_SPECULAR, -0.0f, -0.0f, 0.0f, 1.0f);
   vector_fv(GL_LIGHT2, GL_SPECULAR, -0.0f, 0.5f, -0.0f, 1.0f);

   /* Integer colours (Table 2.9) and plain integer positions. */
   vector_iv(GL_LIGHT3, GL_AMBIENT, INT_MAX, INT_MIN, 0, 1);
   vector_iv(GL_LIGHT3, GL_DIFFUSE, -1, 1073741823, 123456789, -987654321);
   vector_iv(GL_LIGHT3, GL_SPECULAR, 1073741824, -1073741824, 2147483520, 16777217);
   vector_iv(GL_LIGHT3, GL_POSITION, 1, -2, 3, 16777217);
   vector_iv(GL_LIGHT3, GL_SPOT_DIRECTION, 5, -7, 0, 0);
   vector_iv(GL_LIGHT3, GL_SPOT_EXPONENT, 129, 0, 0, 0);
   vector_iv(GL_LIGHT3, GL_SPOT_EXPONENT, 17, 0, 0, 0);
   vector_iv(GL_LIGHT3, GL_SPOT_CUTOFF, 180, 0, 0, 0);
   vector_iv(GL_LIGHT3, GL_SPOT_CUTOFF, 91, 0, 0, 0);
   vector_iv(GL_LIGHT3, GL_LINEAR_ATTENUATION, 3, 0, 0, 0);
   vector_iv(GL_LIGHT3, GL_LINEAR_ATTENUATION, -3, 0, 0, 0);

   /* glGetLightiv rounding of non-colour values. */
   vector_fv(GL_LIGHT4, GL_POSITION, 1.7f, -1.7f, 2.5f, -2.5f);
   vector_fv(GL_LIGHT4, GL_POSITION, 3e9f, -3e9f, nan, 0.49999997f);
   vector_fv(GL_LIGHT4, GL_SPOT_DIRECTION, 0.5f, -0.5f, 1.5f, 0.0f);
   scalar_fv(GL_LIGHT4, GL_SPOT_EXPONENT, 127.6f);
   scalar_fv(GL_LIGHT4, GL_SPOT_CUTOFF, 89.5f);
   scalar_fv(GL_LIGHT4, GL_QUADRATIC_ATTENUATION, 1e10f);

   /* Scalar calls with multi-valued pnames: the spec says INVALID_ENUM. */
   scalar_f(GL_LIGHT5, GL_POSITION, 3.0f);
   scalar_f(GL_LIGHT5, GL_AMBIENT, 0.5f);
   scalar_f(GL_LIGHT5, GL_SPOT_DIRECTION, 2.0f);
   scalar_i(GL_LIGHT5, GL_DIFFUSE, INT_MAX);
   scalar_i(GL_LIGHT5, GL_POSITION, 7);
   scalar_f(GL_LIGHT5, GL_SPOT_CUTOFF, 12.0f);
   scalar_f(GL_LIGHT5, GL_SPOT_CUTOFF, 100.0f);
   scalar_i(GL_LIGHT5, GL_SPOT_EXPONENT, 100);
   scalar_f(GL_LIGHT5, GL_SHININESS, 1.0f);

   /* POSITION by the whole modelview; SPOT_DIRECTION by its upper-left 3x3 only. */
   {
      const float translate[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 10, 20, 30, 1 };
      load_modelview(translate, "translate(10,20,30)");
      vector_fv(GL_LIGHT6, GL_POSITION, 1, 2, 3, 1);
      vector_fv(GL_LIGHT6, GL_POSITION, 1, 2, 3, 0);
      vector_fv(GL_LIGHT6, GL_POSITION, 1, 2, 3, 2);
      vector_fv(GL_LIGHT6, GL_SPOT_DIRECTION, 0, 1, -1, 0);
      /* Rotation by 90 degrees about z: x -> y, y -> -x. */
      const float rot[16] = { 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
      load_modelview(rot, "rotate90z");
      vector_fv(GL_LIGHT6, GL_POSITION, 1, 2, 3, 1);
      vector_fv(GL_LIGHT6, GL_SPOT_DIRECTION, 1, 2, 3, 0);
      /* A general matrix (non-affine last row) with awkward values. */
      const float general[16] = { 0.3f, -1.1f, 0.7f, 0.01f, 2.2f, 0.4f, -0.9f, 0.02f,
                                  -0.6f, 1.3f, 0.25f, -0.03f, 4.1f, -3.7f, 2.9f, 1.1f };
      load_modelview(general, "general");
      vector_fv(GL_LIGHT7, GL_POSITION, 0.123f, -4.56f, 7.89f, 1.0f);
      vector_fv(GL_LIGHT7, GL_POSITION, -2.5f, 0.333f, 1.0f, 0.0f);
      vector_fv(GL_LIGHT7, GL_SPOT_DIRECTION, 0.1f, 0.2f, -0.97f, 0.0f);
      vector_iv(GL_LIGHT7, GL_POSITION, 3, -4, 5, 1);
      scalar_f(GL_LIGHT7, GL_POSITION, 1.5f);
      scalar_f(GL_LIGHT7, GL_SPOT_DIRECTION, 1.5f);
      glLoadIdentity();
   }

   get_all("final", GL_LIGHT6);
   return 0;
}
