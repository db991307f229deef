#include "h.h"
static float Z4[4]={0,0,0,1};
static void base(void){ glPopAttrib(); glPushAttrib(GL_ALL_ATTRIB_BITS); reset(); glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, Z4);
  float amb[4]={0,0,0,1}; glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, amb);
}
int main(){ init(); glPushAttrib(GL_ALL_ATTRIB_BITS);
  float c[4]={1,1,1,1};
  /* E1: n.VP exactly 0, shininess 10, specular white: h = norm((1,0,0)+(0,0,1)), n.h=.707 */
  { base(); float pos[4]={1,0,0,0}; glLightfv(GL_LIGHT0,GL_POSITION,pos);
    float s[4]={1,1,1,1}; glMaterialfv(GL_FRONT,GL_SPECULAR,s); glMaterialf(GL_FRONT,GL_SHININESS,10);
    float v[4]={0,0.5,-0.5,1}, n[3]={0,0,1}; tri(v,n,c,0); show("E1 n.l=0 shin10 (f=0 -> 0)"); }
  /* E2a: shininess 0, n.l>0, n.h<0: l=norm(0.1,0,-1), n=(-0.3,0,-0.95) normalised */
  { base(); float pos[4]={0.1,0,-1,0}; glLightfv(GL_LIGHT0,GL_POSITION,pos);
    float d[4]={0,0,0,1}; glMaterialfv(GL_FRONT,GL_DIFFUSE,d);
    float s[4]={1,1,1,1}; glMaterialfv(GL_FRONT,GL_SPECULAR,s); glMaterialf(GL_FRONT,GL_SHININESS,0);
    float v[4]={0,0.5,-0.5,1}, n[3]={-0.3,0,-0.95}; tri(v,n,c,0); show("E2a shin0 n.h<0<n.l (degenerate: 1)"); }
  /* E2b: same but two-sided with back shininess 5 -> non-degenerate LIT path, pow(0,0) */
  { base(); float pos[4]={0.1,0,-1,0}; glLightfv(GL_LIGHT0,GL_POSITION,pos);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE,1);
    float d[4]={0,0,0,1}; glMaterialfv(GL_FRONT_AND_BACK,GL_DIFFUSE,d);
    float s[4]={1,1,1,1}; glMaterialfv(GL_FRONT_AND_BACK,GL_SPECULAR,s); glMaterialf(GL_FRONT,GL_SHININESS,0);
    glMaterialf(GL_BACK,GL_SHININESS,5);
    float v[4]={0,0.5,-0.5,1}, n[3]={-0.3,0,-0.95}; tri(v,n,c,0); show("E2b twoside front shin0 n.h<0 (pow(0,0))");
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE,0);}
  /* E2c: shininess 0 with n.h>0 exactly: spec=1 */
  /* E3: cutoff 90, exponent 0, vertex exactly at 90 deg: light at (0,0,0,1), spot dir (1,0,0), vertex (0,0.5,-0.5): -VP.s = 0 */
  { base(); float pos[4]={0,0,0,1}; glLightfv(GL_LIGHT0,GL_POSITION,pos);
    float sd[3]={1,0,0}; glLightfv(GL_LIGHT0,GL_SPOT_DIRECTION,sd); glLightf(GL_LIGHT0,GL_SPOT_CUTOFF,90);
    float la[4]={1,1,1,1}; glLightfv(GL_LIGHT0,GL_AMBIENT,la); float am[4]={0.5,0.5,0.5,1}; glMaterialfv(GL_FRONT,GL_AMBIENT,am);
    float v[4]={0,0.5,-0.5,1}, n[3]={0,0,1}; tri(v,n,c,0); show("E3a cutoff90 x=0 (ambient .5 if spot=1)");
    float v2[4]={-0.5,0.5,-0.5,1}; tri(v2,n,c,0); show("E3b cutoff90 behind");
    float v3[4]={0.5,0.5,-0.5,1}; tri(v3,n,c,0); show("E3c cutoff90 in front (.5 expected)");
  }
  /* E4: cutoff 0, exact alignment: directional light (0,0,1,0) spot dir (0,0,-1) -> x=1 */
  { base(); float pos[4]={0,0,1,0}; glLightfv(GL_LIGHT0,GL_POSITION,pos);
    glLightf(GL_LIGHT0,GL_SPOT_CUTOFF,0);
    float v[4]={0,0.5,-0.5,1}, n[3]={0,0,1}; tri(v,n,c,0); show("E4a dir spot cutoff0 x=1 (spec:0.8, strict:0)");
    glLightf(GL_LIGHT0,GL_SPOT_CUTOFF,1); tri(v,n,c,0); show("E4b dir spot cutoff1 x=1 (0.8)");
    glLightf(GL_LIGHT0,GL_SPOT_EXPONENT,2); float sd[3]={0,0.01,-1}; glLightfv(GL_LIGHT0,GL_SPOT_DIRECTION,sd);
    tri(v,n,c,0); show("E4c dir spot exp2 nonunit dir");
  }
  /* E5: positional light with attenuation, vertex w=2 */
  { base(); float pos[4]={0,0.5,1.5,1}; glLightfv(GL_LIGHT0,GL_POSITION,pos);
    glLightf(GL_LIGHT0,GL_CONSTANT_ATTENUATION,1); glLightf(GL_LIGHT0,GL_LINEAR_ATTENUATION,0.5); glLightf(GL_LIGHT0,GL_QUADRATIC_ATTENUATION,0.25);
    float d[4]={1,1,1,1}; glMaterialfv(GL_FRONT,GL_DIFFUSE,d);
    float v[4]={0,0.5,-0.5,1}, n[3]={0,0,1}; tri(v,n,c,0); show("E5a dist2 k=(1,.5,.25) (1/3)");
    float v2[4]={0,1,-1,2}; tri(v2,n,c,0); show("E5b same point w=2 (spec 1/3)");
    float pos2[4]={0,1,3,2}; glLightfv(GL_LIGHT0,GL_POSITION,pos2);
    tri(v,n,c,0); show("E5c light w=2 (1/3)");
  }
  return 0;}
