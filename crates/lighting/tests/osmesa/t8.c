#include "h.h"
/* Lit colours that are NaN: what the output clamp makes of them. A specular term that
 * overflows, pow(n·h, srm) = inf with n·h > 1 (a normal of length 3, no NORMALIZE), times a
 * light-product channel of 0 gives NaN; of 1, +inf; of -1, -inf. Emission and diffuse alpha NaN
 * are set directly. */
static float Z4[4]={0,0,0,1};
int main(){ init(); reset(); glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, Z4);
  float pos[4]={0,0,1,0}, spec[4]={0,1,-1,1}, one[4]={1,1,1,1};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_AMBIENT, Z4); glLightfv(GL_LIGHT0, GL_DIFFUSE, Z4);
  glLightfv(GL_LIGHT0, GL_SPECULAR, spec);
  glMaterialfv(GL_FRONT, GL_AMBIENT, Z4); glMaterialfv(GL_FRONT, GL_DIFFUSE, Z4);
  glMaterialfv(GL_FRONT, GL_SPECULAR, one); glMaterialf(GL_FRONT, GL_SHININESS, 124.5f);
  float v[4]={0,0.5,-0.5,1}, n[3]={0,0,3}, c[4]={1,1,1,1};
  tri(v,n,c,0); show("specular NaN, +inf, -inf (expect 1 1 0 1)");
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  glEnable(GL_COLOR_SUM);
  tri(v,n,c,0); show("separate: primary 0 + secondary (1 1 0)");
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  glLightfv(GL_LIGHT0, GL_SPECULAR, Z4);
  float em[4]={NAN,0.5f,INFINITY,1}; glMaterialfv(GL_FRONT, GL_EMISSION, em);
  float dif[4]={0,0,0,NAN}; glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
  float n1[3]={0,0,1};
  tri(v,n1,c,0); show("emission (NaN .5 inf), diffuse alpha NaN (1 .5 1 1)");
  return 0;}
