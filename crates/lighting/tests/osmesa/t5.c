#include "h.h"
#include <math.h>
static void setup_state(int local, int separate){
  glPopAttrib(); glPushAttrib(GL_ALL_ATTRIB_BITS); reset();
  glEnable(GL_LIGHTING);
  float sa[4]={0.1,0.15,0.2,1}; glLightModelfv(GL_LIGHT_MODEL_AMBIENT, sa);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE,1);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER,local);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, separate?GL_SEPARATE_SPECULAR_COLOR:GL_SINGLE_COLOR);
  /* light 0: directional spot */
  glEnable(GL_LIGHT0);
  float p0[4]={0.2,0.3,1,0}, d0[4]={0.6,0.5,0.4,1}, s0[4]={0.5,0.5,0.5,1}, a0[4]={0.05,0.02,0.01,1}, sd0[3]={-0.2,-0.3,-1.05};
  glLightfv(GL_LIGHT0,GL_POSITION,p0); glLightfv(GL_LIGHT0,GL_DIFFUSE,d0); glLightfv(GL_LIGHT0,GL_SPECULAR,s0); glLightfv(GL_LIGHT0,GL_AMBIENT,a0);
  glLightfv(GL_LIGHT0,GL_SPOT_DIRECTION,sd0); glLightf(GL_LIGHT0,GL_SPOT_CUTOFF,20); glLightf(GL_LIGHT0,GL_SPOT_EXPONENT,3);
  /* light 2: positional attenuated spot */
  glEnable(GL_LIGHT2);
  float p2[4]={1,2,1,1}, d2[4]={0.3,0.6,0.9,1}, s2[4]={0.8,0.7,0.6,1}, a2[4]={0.1,0.1,0.1,1}, sd2[3]={-1,-2,-2};
  glLightfv(GL_LIGHT2,GL_POSITION,p2); glLightfv(GL_LIGHT2,GL_DIFFUSE,d2); glLightfv(GL_LIGHT2,GL_SPECULAR,s2); glLightfv(GL_LIGHT2,GL_AMBIENT,a2);
  glLightfv(GL_LIGHT2,GL_SPOT_DIRECTION,sd2); glLightf(GL_LIGHT2,GL_SPOT_CUTOFF,60); glLightf(GL_LIGHT2,GL_SPOT_EXPONENT,5);
  glLightf(GL_LIGHT2,GL_CONSTANT_ATTENUATION,0.5); glLightf(GL_LIGHT2,GL_LINEAR_ATTENUATION,0.2); glLightf(GL_LIGHT2,GL_QUADRATIC_ATTENUATION,0.1);
  /* light 5: positional from below-left, no attenuation */
  glEnable(GL_LIGHT5);
  float p5[4]={-2,-1,0.5,1}, d5[4]={0.4,0.2,0.2,1}, s5[4]={0.3,0.3,0.9,1};
  glLightfv(GL_LIGHT5,GL_POSITION,p5); glLightfv(GL_LIGHT5,GL_DIFFUSE,d5); glLightfv(GL_LIGHT5,GL_SPECULAR,s5);
  float fa[4]={0.3,0.2,0.1,1}, fd[4]={0.7,0.6,0.5,0.8}, fs[4]={0.9,0.9,0.9,1}, fe[4]={0.02,0.01,0,1};
  glMaterialfv(GL_FRONT,GL_AMBIENT,fa); glMaterialfv(GL_FRONT,GL_DIFFUSE,fd); glMaterialfv(GL_FRONT,GL_SPECULAR,fs); glMaterialfv(GL_FRONT,GL_EMISSION,fe); glMaterialf(GL_FRONT,GL_SHININESS,24);
  float ba[4]={0.1,0.3,0.2,1}, bd[4]={0.2,0.7,0.3,0.6}, bs[4]={0.4,0.4,0.4,1};
  glMaterialfv(GL_BACK,GL_AMBIENT,ba); glMaterialfv(GL_BACK,GL_DIFFUSE,bd); glMaterialfv(GL_BACK,GL_SPECULAR,bs); glMaterialf(GL_BACK,GL_SHININESS,7);
}
int main(){ init(); glPushAttrib(GL_ALL_ATTRIB_BITS);
  float vs[4][4]={{0,0.5,-0.5,1},{0.3,0.2,-1.2,1},{-0.4,0.6,-0.3,1},{0.1,0.9,-2,1}};
  float ns[4][3]={{0,0,1},{0.36,0.48,0.8},{-0.6,0,0.8},{0,-0.6,-0.8}};
  float c[4]={1,1,1,1};
  for(int cfg=0;cfg<4;cfg++){ int local=cfg&1, sep=cfg>>1;
    for(int i=0;i<4;i++){ setup_state(local,sep);
      for(int back=0;back<2;back++){ tri(vs[i],ns[i],c,back); float *p=buf+(2*W+4)*4;
        printf("[%d, %d, %d, %d, %.6f, %.6f, %.6f, %.6f],\n", local, sep, i, back, p[0],p[1],p[2],p[3]); }
    }}
  return 0;}
