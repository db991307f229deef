#include "h.h"
static float Z4[4]={0,0,0,1};
static void base(void){ glPopAttrib(); glPushAttrib(GL_ALL_ATTRIB_BITS); reset(); glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, Z4);
  float amb[4]={0,0,0,1}; glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, amb);
}
static void run(GLenum face, GLenum mode, float *ld, float *cc, float *fd, const char *name){
  base(); glLightModeli(GL_LIGHT_MODEL_TWO_SIDE,1);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, ld);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, fd);
  glColorMaterial(face, mode); glEnable(GL_COLOR_MATERIAL);
  float v[4]={0,0.5,-0.5,1}, n2[3]={0,0,-1};
  tri(v,n2,cc,1); show(name);
}
int main(){ init(); glPushAttrib(GL_ALL_ATTRIB_BITS);
  float w[4]={1,1,1,1}, h[4]={0.5,0.25,0.125,1}, c1[4]={0.5,0.7,0.9,0.4}, c2[4]={0.1,0.2,0.3,0.4}, fd[4]={0.8,0.8,0.8,1}, fd2[4]={0.3,0.6,0.9,1};
  run(GL_BACK, GL_DIFFUSE, w, c1, fd, "back diff, light w, c1");
  run(GL_BACK, GL_DIFFUSE, w, c2, fd, "back diff, light w, c2");
  run(GL_BACK, GL_DIFFUSE, h, c1, fd, "back diff, light h, c1");
  run(GL_BACK, GL_DIFFUSE, h, c1, fd2, "back diff, light h, c1, fd2");
  run(GL_FRONT_AND_BACK, GL_DIFFUSE, h, c1, fd2, "F&B diff, light h, c1");
  run(GL_BACK, GL_AMBIENT_AND_DIFFUSE, h, c1, fd2, "back A&D, light h, c1");
  run(GL_BACK, GL_EMISSION, h, c1, fd2, "back emis, light h, c1 (c1 + .8*h)");
  return 0;}
