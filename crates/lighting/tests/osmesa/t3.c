#include "h.h"
static float Z4[4]={0,0,0,1};
static void base(void){ glPopAttrib(); glPushAttrib(GL_ALL_ATTRIB_BITS); reset(); glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, Z4);
  float amb[4]={0,0,0,1}; glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, amb);
}
int main(){ init(); glPushAttrib(GL_ALL_ATTRIB_BITS);
  float c[4]={1,1,1,1};
  float v[4]={0,0.5,-0.5,1}, nz[3]={0,0,1};
  /* E6 separate specular: diffuse .8*.8=.64 in primary; spec: l=(0,.6,.8) h=norm(0,.6,1.8), n.h=1.8/sqrt(3.6)=0.948683 ^10 */
  { base(); float pos[4]={0,3,4,0}; glLightfv(GL_LIGHT0,GL_POSITION,pos);
    float s[4]={1,0.5,0.25,0.3}; glMaterialfv(GL_FRONT,GL_SPECULAR,s); glMaterialf(GL_FRONT,GL_SHININESS,10);
    tri(v,nz,c,0); show("E6a single: .64+spec");
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glDisable(GL_LIGHT0); tri(v,nz,c,0); show("E6b no light");
    glEnable(GL_LIGHT0);
    float d[4]={0,0,0,0.5}; glMaterialfv(GL_FRONT,GL_DIFFUSE,d);
    tri(v,nz,c,0); show("E6c separate, diffuse 0 a=.5 (prim+sec)");
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    tri(v,nz,c,0); show("E6d single, diffuse 0 a=.5");
    glEnable(GL_COLOR_SUM); glSecondaryColor3f(0,1,0);
    tri(v,nz,c,0); show("E6e single + COLOR_SUM + sec(0,1,0)");
    glDisable(GL_LIGHTING); glColor4f(0.1,0.1,0.1,1);
    glBegin(GL_TRIANGLES); glVertex3f(-90,-90,-.5); glVertex3f(90,-90,-.5);glVertex3f(0,.5,-.5); glEnd(); glFinish(); show("E6f unlit + COLOR_SUM: .1 + (0,1,0)");
  }
  /* E7 two-side colour material on back: colour (0.5,0.7,0.9,0.4) */
  { base(); glLightModeli(GL_LIGHT_MODEL_TWO_SIDE,1);
    glEnable(GL_COLOR_MATERIAL);
    float cc[4]={0.5,0.7,0.9,0.4}; float n2[3]={0,0,-1};
    tri(v,n2,cc,1); show("E7a back, n=-z, CM A&D (expect .5 .7 .9 .4)");
    tri(v,nz,cc,0); show("E7b front n=z (expect .5 .7 .9 .4)");
    glColorMaterial(GL_BACK, GL_DIFFUSE);
    tri(v,n2,cc,1); show("E7c back CM BACK DIFFUSE");
    glColorMaterial(GL_FRONT, GL_EMISSION); 
    float e[4]={0,0,0,1}; glMaterialfv(GL_FRONT_AND_BACK,GL_DIFFUSE,e); // resets; CM front emission active
    tri(v,nz,cc,0); show("E7d front CM EMISSION, diffuse 0 (.5 .7 .9 a=1)");
  }
  /* E8 local viewer, positional light at (0,0.5,1.5), vertex (0.5,0.5,-0.5): spec */
  { base(); float pos[4]={1,0.5,0.5,1}; glLightfv(GL_LIGHT0,GL_POSITION,pos);
    float d[4]={0,0,0,1}; glMaterialfv(GL_FRONT,GL_DIFFUSE,d);
    float s[4]={1,1,1,1}; glMaterialfv(GL_FRONT,GL_SPECULAR,s); glMaterialf(GL_FRONT,GL_SHININESS,20);
    float v2[4]={0.5,0.5,-0.5,1};
    tri(v2,nz,c,0); show("E8a nonlocal positional spec");
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER,1);
    tri(v2,nz,c,0); show("E8b local viewer");
  }
  /* E9 negative light diffuse */
  { base(); float dn[4]={-1,0.5,2,1}; glLightfv(GL_LIGHT0,GL_DIFFUSE,dn);
    float e[4]={0.5,0.5,0.5,1}; glMaterialfv(GL_FRONT,GL_EMISSION,e);
    tri(v,nz,c,0); show("E9 emission .5 + .8*(-1,.5,2) = (-.3,.9,2.1)");
  }
  /* E10 pow accuracy n.h=0.948683 ^10 = 0.590490 */
  { base(); float pos[4]={0,3,4,0}; glLightfv(GL_LIGHT0,GL_POSITION,pos);
    float d[4]={0,0,0,1}; glMaterialfv(GL_FRONT,GL_DIFFUSE,d);
    float s[4]={1,1,1,1}; glMaterialfv(GL_FRONT,GL_SPECULAR,s); glMaterialf(GL_FRONT,GL_SHININESS,10);
    tri(v,nz,c,0); show("E10 (0.9486833)^10=0.5904900");
    glMaterialf(GL_FRONT,GL_SHININESS,128); tri(v,nz,c,0); show("E10b ^128 =");
    printf("  exact: %.7f %.7f\n", powf(1.8f/sqrtf(3.6f),10), powf(1.8f/sqrtf(3.6f),128));
  }
  /* E11 one-sided back-lit: ambient only */
  { base(); float la[4]={0.5,0.5,0.5,1}; glLightfv(GL_LIGHT0,GL_AMBIENT,la); float am[4]={1,1,1,1}; glMaterialfv(GL_FRONT,GL_AMBIENT,am);
    float s[4]={1,1,1,1}; glMaterialfv(GL_FRONT,GL_SPECULAR,s); glMaterialf(GL_FRONT,GL_SHININESS,0);
    float n2[3]={0,0,-1}; tri(v,n2,c,0); show("E11 one-sided backlit: .5 only");
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE,1); tri(v,n2,c,1); show("E11b two-sided back face: .5+.8+1 clamp");
  }
  /* E12 LIGHT1 only defaults */
  { base(); glDisable(GL_LIGHT0); glEnable(GL_LIGHT1); float am[4]={1,1,1,1}; glMaterialfv(GL_FRONT,GL_AMBIENT,am);
    float la[4]={0.25,0.5,0.75,1}; glLightfv(GL_LIGHT1,GL_AMBIENT,la);
    tri(v,nz,c,0); show("E12 LIGHT1 ambient only .25 .5 .75");
  }
  return 0;}
