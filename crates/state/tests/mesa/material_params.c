/* glMaterial / glGetMaterial / glColorMaterial. */
#include "probe.h"
#include <limits.h>
#include <math.h>

static const GLenum material_pnames[] = {
   GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS, GL_COLOR_INDEXES, GL_AMBIENT_AND_DIFFUSE, GL_POSITION,
};
static const GLenum faces[] = { GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, GL_LEFT };

static void get_all(const char *what)
{
   char label[192];
   for (unsigned f = 0; f < 4; f++) {
      for (unsigned p = 0; p < sizeof material_pnames / sizeof material_pnames[0]; p++) {
         float fv[4];
         int iv[4];
         fill_f(fv, 4);
         glGetMaterialfv(faces[f], material_pnames[p], fv);
         snprintf(label, sizeof label, "%s face=0x%04x pname=0x%04x fv", what, faces[f], material_pnames[p]);
         floats(label, fv, 4);
         fill_i(iv, 4);
         glGetMaterialiv(faces[f], material_pnames[p], iv);
         snprintf(label, sizeof label, "%s face=0x%04x pname=0x%04x iv", what, faces[f], material_pnames[p]);
         ints(label, iv, 4);
      }
   }
}

/* The front and back values of one pname, as floats. */
static void get_pname(const char *what, GLenum pname)
{
   char label[192];
   for (unsigned f = 0; f < 2; f++) {
      float fv[4];
      int iv[4];
      fill_f(fv, 4);
      glGetMaterialfv(faces[f], pname, fv);
      snprintf(label, sizeof label, "%s face=0x%04x pname=0x%04x fv", what, faces[f], pname);
      floats(label, fv, 4);
      fill_i(iv, 4);
      glGetMaterialiv(faces[f], pname, iv);
      snprintf(label, sizeof label, "%s face=0x%04x pname=0x%04x iv", what, faces[f], pname);
      ints(label, iv, 4);
   }
}

static void get_state(const char *what)
{
   get_pname(what, GL_AMBIENT);
   get_pname(what, GL_DIFFUSE);
   get_pname(what, GL_SPECULAR);
   get_pname(what, GL_EMISSION);
   get_pname(what, GL_SHININESS);
   get_pname(what, GL_COLOR_INDEXES);
}

static void mfv(GLenum face, GLenum pname, float a, float b, float c, float d)
{
   char label[160];
   float v[4] = { a, b, c, d };
   glMaterialfv(face, pname, v);
   snprintf(label, sizeof label, "Materialfv face=0x%04x pname=0x%04x %08x %08x %08x %08x", face, pname, probe_bits(a),
            probe_bits(b), probe_bits(c), probe_bits(d));
   step(label);
   get_state(label);
}

static void miv(GLenum face, GLenum pname, int a, int b, int c, int d)
{
   char label[160];
   int v[4] = { a, b, c, d };
   glMaterialiv(face, pname, v);
   snprintf(label, sizeof label, "Materialiv face=0x%04x pname=0x%04x %d %d %d %d", face, pname, a, b, c, d);
   step(label);
   get_state(label);
}

static void color_material(GLenum face, GLenum mode)
{
   char label[96];
   int v[2];
   glColorMaterial(face, mode);
   snprintf(label, sizeof label, "ColorMaterial face=0x%04x mode=0x%04x", face, mode);
   step(label);
   fill_i(v, 2);
   glGetIntegerv(GL_COLOR_MATERIAL_FACE, &v[0]);
   glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, &v[1]);
   snprintf(label, sizeof label, "ColorMaterial face=0x%04x mode=0x%04x state", face, mode);
   ints(label, v, 2);
}

int main(void)
{
   probe_init();
   get_all("default");
   {
      int v[2];
      glGetIntegerv(GL_COLOR_MATERIAL_FACE, &v[0]);
      glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, &v[1]);
      ints("default ColorMaterial state", v, 2);
   }

   mfv(GL_FRONT, GL_AMBIENT, 0.1f, 0.2f, 0.3f, 0.4f);
   mfv(GL_BACK, GL_DIFFUSE, 0.5f, -0.6f, 1.7f, 0.8f);
   mfv(GL_FRONT_AND_BACK, GL_SPECULAR, 0.9f, 0.25f, 0.125f, 1.0f);
   mfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, 0.3f, 0.35f, 0.4f, 0.45f);
   mfv(GL_BACK, GL_EMISSION, 0.05f, 0.0f, 2.0f, 1.0f);
   mfv(GL_FRONT, GL_SHININESS, 10.5f, 0, 0, 0);
   mfv(GL_BACK, GL_SHININESS, 128.0f, 0, 0, 0);
   mfv(GL_FRONT, GL_SHININESS, 128.00002f, 0, 0, 0);
   mfv(GL_FRONT, GL_SHININESS, -1.0f, 0, 0, 0);
   mfv(GL_FRONT, GL_SHININESS, -0.0f, 0, 0, 0);
   mfv(GL_BACK, GL_SHININESS, NAN, 0, 0, 0);
   mfv(GL_FRONT_AND_BACK, GL_SHININESS, INFINITY, 0, 0, 0);
   mfv(GL_FRONT, GL_SHININESS, 2.5f, 0, 0, 0);
   mfv(GL_BACK, GL_SHININESS, 3.5f, 0, 0, 0);
   mfv(GL_FRONT, GL_COLOR_INDEXES, 1.5f, 2.5f, -3.5f, 0);
   mfv(GL_BACK, GL_COLOR_INDEXES, 3e9f, 0.49999997f, -0.5f, 0);
   mfv(GL_LEFT, GL_AMBIENT, 1, 1, 1, 1);
   mfv(GL_LEFT, GL_SHININESS, 500, 0, 0, 0);
   mfv(GL_FRONT, GL_POSITION, 1, 1, 1, 1);
   mfv(GL_FRONT, GL_SPOT_EXPONENT, 1, 0, 0, 0);
   mfv(GL_FRONT_AND_BACK, GL_FRONT, 1, 0, 0, 0);

   miv(GL_FRONT, GL_AMBIENT, INT_MAX, INT_MIN, 0, 1073741824);
   miv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, -1, 1, 123456789, INT_MAX);
   miv(GL_FRONT, GL_SHININESS, 7, 0, 0, 0);
   miv(GL_FRONT, GL_SHININESS, 129, 0, 0, 0);
   miv(GL_FRONT_AND_BACK, GL_COLOR_INDEXES, 3, -4, 16777217, 0);
   miv(GL_FRONT, GL_POSITION, 1, 1, 1, 1);

   /* Scalar calls. */
   glMaterialf(GL_FRONT, GL_SHININESS, 42.0f);
   step("Materialf FRONT SHININESS 42");
   get_state("Materialf FRONT SHININESS 42");
   glMaterialf(GL_FRONT, GL_SHININESS, 200.0f);
   step("Materialf FRONT SHININESS 200");
   glMateriali(GL_BACK, GL_SHININESS, 9);
   step("Materiali BACK SHININESS 9");
   get_state("Materiali BACK SHININESS 9");
   {
      /* Mesa forwards a one-value array to glMaterialfv here: only the first component is defined. */
      float v[4];
      glMaterialf(GL_FRONT, GL_EMISSION, 0.5f);
      step("Materialf FRONT EMISSION 0.5");
      fill_f(v, 4);
      glGetMaterialfv(GL_FRONT, GL_EMISSION, v);
      floats("Materialf FRONT EMISSION 0.5 first", v, 1);
      glMateriali(GL_FRONT, GL_EMISSION, 3);
      step("Materiali FRONT EMISSION 3");
      fill_f(v, 4);
      glGetMaterialfv(GL_FRONT, GL_EMISSION, v);
      floats("Materiali FRONT EMISSION 3 first", v, 1);
   }
   /* Give FRONT EMISSION defined values again. */
   mfv(GL_FRONT, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);

   /* glColorMaterial errors and state. */
   color_material(GL_FRONT, GL_SHININESS);
   color_material(GL_FRONT, GL_COLOR_INDEXES);
   color_material(GL_LEFT, GL_AMBIENT);
   color_material(GL_FRONT, GL_POSITION);
   color_material(GL_BACK, GL_EMISSION);
   color_material(GL_FRONT_AND_BACK, GL_SPECULAR);
   color_material(GL_FRONT, GL_DIFFUSE);
   color_material(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);

   /* Tracking: enabling copies the current colour; glMaterial of a tracked parameter is ignored. */
   glColor4f(0.1f, 0.2f, 0.3f, 0.4f);
   glEnable(GL_COLOR_MATERIAL);
   step("Enable COLOR_MATERIAL");
   get_state("Enable COLOR_MATERIAL");
   mfv(GL_FRONT, GL_AMBIENT, 0.6f, 0.6f, 0.6f, 0.6f);
   mfv(GL_FRONT, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 0.7f);
   mfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, 0.8f, 0.8f, 0.8f, 0.8f);
   color_material(GL_BACK, GL_EMISSION);
   get_state("ColorMaterial while enabled");
   mfv(GL_FRONT_AND_BACK, GL_EMISSION, 0.9f, 0.9f, 0.9f, 0.9f);
   glColor4f(0.5f, 0.25f, 0.125f, 1.0f);
   step("Color4f while enabled");
   get_state("Color4f while enabled");
   glDisable(GL_COLOR_MATERIAL);
   step("Disable COLOR_MATERIAL");
   glColor4f(1, 1, 1, 1);
   get_state("after Disable");
   mfv(GL_BACK, GL_EMISSION, 0.0f, 0.1f, 0.2f, 1.0f);
   return 0;
}
