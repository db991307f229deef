#include "h.h"
static float Z4[4]={0,0,0,1};
static void base(void){ glPopAttrib(); glPushAttrib(GL_ALL_ATTRIB_BITS); reset(); glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, Z4);
  float amb[4]={0,0,0,1}; glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, amb);
}
int main(){ init(); glPushAttrib(GL_ALL_ATTRIB_BITS);
  float c[4]={1,1,1,1};
  { base(); float pos[4]={0,3,4,0}; glLightfv(GL_LIGHT0,GL_POSITION,pos);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE,1);
    float d[4]={0,0,0,1}; glMaterialfv(GL_FRONT_AND_BACK,GL_DIFFUSE,d);
    float s[4]={0.5,0.5,0.5,1}; glMaterialfv(GL_FRONT_AND_BACK,GL_SPECULAR,s); glMaterialf(GL_FRONT,GL_SHININESS,0);
    glMaterialf(GL_BACK,GL_SHININESS,5);
    float v[4]={0,0.5,-0.5,1}, n[3]={0,0,1}; tri(v,n,c,0); show("E2c twoside front shin0 n.h>0 (expect .5)");
    /* back face of the same: back normal -n: n.l = -0.8 -> 0 */
    float n2[3]={0,0,-1}; tri(v,n2,c,1); show("E2d back: -n = z, shin 5: 0.5*0.9^2.5");
  }
  return 0;}
