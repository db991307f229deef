#include "h.h"
/* Tiny attenuation: does llvmpipe drop a light whose att < 1e-3 (as the old tnl path does)? */
static float Z4[4]={0,0,0,1};
int main(){ init(); reset(); glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, Z4);
  float one[4]={1,1,1,1}; glMaterialfv(GL_FRONT, GL_AMBIENT, one);
  float d[4]={0,0,0,1}; glMaterialfv(GL_FRONT, GL_DIFFUSE, d);
  glLightfv(GL_LIGHT0, GL_AMBIENT, one);
  float pos[4]={0,0.5,1.5,1}; glLightfv(GL_LIGHT0,GL_POSITION,pos);
  glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 2000);
  float v[4]={0,0.5,-0.5,1}, n[3]={0,0,1}, c[4]={1,1,1,1};
  tri(v,n,c,0); show("att = 1/2000 ambient (tnl: 0; expect 0.0005)");
  return 0;}
