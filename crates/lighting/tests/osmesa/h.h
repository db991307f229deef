#define GL_GLEXT_PROTOTYPES
#include <math.h>
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#define W 8
static float buf[W*W*4];
static OSMesaContext ctx;
static void init(void){
  ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  if(!OSMesaMakeCurrent(ctx, buf, GL_FLOAT, W, W)){ printf("makecurrent failed\n"); exit(1);}
}
static void reset(void){
  glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-100,100,-100,100,-100,100);
  glMatrixMode(GL_MODELVIEW); glLoadIdentity();
  glShadeModel(GL_FLAT); glDisable(GL_DEPTH_TEST);
  glClearColor(0.123,0.123,0.123,0.123); glClear(GL_COLOR_BUFFER_BIT);
}
/* draw a flat triangle whose provoking (last) vertex is v with normal n and colour c; back=1 -> CW */
static void tri(const float *v, const float *n, const float *c, int back){
  glBegin(GL_TRIANGLES);
  glNormal3f(0,0,1); glColor4f(0,0,0,1);
  if(!back){ glVertex3f(-90,-90,v[2]); glVertex3f(90,-90,v[2]); }
  else { glVertex3f(90,-90,v[2]); glVertex3f(-90,-90,v[2]); }
  glNormal3fv(n); glColor4fv(c);
  if (v[3]==1.0f) glVertex3f(v[0],v[1],v[2]); else glVertex4f(v[0],v[1],v[2],v[3]);
  glEnd(); glFinish();
}
static void show(const char *name){
  float *p = buf + (2*W+4)*4;
  printf("%-40s %.6f %.6f %.6f %.6f  (x255: %.2f %.2f %.2f %.2f)\n", name, p[0],p[1],p[2],p[3], p[0]*255,p[1]*255,p[2]*255,p[3]*255);
}
