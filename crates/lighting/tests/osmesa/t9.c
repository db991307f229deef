/* t9: the arithmetic of llvmpipe's fixed-function vertex program, from lit colours stored
 * exactly in a GL_FLOAT buffer. Each section draws random cases, computes the colour in C by
 * the candidate formulations (no FMA: build with -ffp-contract=off), counts the cases each
 * reproduces bit for bit (cases whose colour clamps at 1 skipped), and prints the first cases
 * where the two differ, as hex floats, for tests/mesa_choices.rs (A, C, D) and the geometry
 * crate's tests/viewport_transform.rs (B).
 *   A  positional light, diffuse: ‖VP‖² and n·VP as DP3 sums, VP̂ = VP/d or VP·(1/d)
 *   B  normal through (M⁻¹)ᵀ with NORMALIZE, directional light
 *   C  distance attenuation
 *   D  the order of the lighting sums (two lights, ambient, diffuse, specular, emission)
 * Build and run: gcc -O1 -ffp-contract=off t9.c -o /tmp/t9 -lOSMesa -lm && /tmp/t9 */
#include "h.h"
static unsigned seed = 12345;
static float rnd(void){ seed = seed*1664525u + 1013904223u; return (float)(seed>>8)/(float)(1u<<24); }
/* glam's and C's order, and the vertex program's */
static float dot_c(const float*a,const float*b){ volatile float t=a[0]*b[0], u=a[1]*b[1], w=a[2]*b[2]; volatile float x=t+u; return x+w; }
static float dp3(const float*a,const float*b){ volatile float t=a[0]*b[0], u=a[1]*b[1], w=a[2]*b[2]; volatile float x=u+w; return t+x; }
static float Z4[4] = {0,0,0,1}, ONE[4] = {1,1,1,1};
/* reset() plus what the sections change: NORMALIZE off, lights 0 and 1 unattenuated */
static void reset_lighting(void){
  reset(); glDisable(GL_NORMALIZE); glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
  for (GLenum l = GL_LIGHT0; l <= GL_LIGHT1; l++) {
    glLightf(l, GL_CONSTANT_ATTENUATION, 1); glLightf(l, GL_LINEAR_ATTENUATION, 0); glLightf(l, GL_QUADRATIC_ATTENUATION, 0);
  }
}
static void lit_white_diffuse(void){
  reset_lighting();
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, Z4);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, Z4); glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, Z4);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, ONE);
  glLightfv(GL_LIGHT0, GL_AMBIENT, Z4); glLightfv(GL_LIGHT0, GL_DIFFUSE, ONE); glLightfv(GL_LIGHT0, GL_SPECULAR, Z4);
}
static void report(const char *what, int old_ok, int new_ok, int n){ printf("%s: old %d, new %d of %d\n", what, old_ok, new_ok, n); }
static void rnd_vertex_and_light(float *v, float *p){
  v[0] = 10 + 20*rnd(); v[1] = 20 + 50*rnd(); v[2] = -5 + 10*rnd(); v[3] = 1;
  p[0] = v[0] + 40*(rnd()-0.5f); p[1] = v[1] + 40*(rnd()-0.5f); p[2] = v[2] + 20 + 30*rnd(); p[3] = 1;
}
int main(void){
  init();
  enum { N = 2000 };
  { int o=0, w=0, n=0, shown=0;
    for (int k=0;k<N;k++){
      lit_white_diffuse();
      float v[4], p[4], nn[3] = {0.2f*(rnd()-0.5f), 0.2f*(rnd()-0.5f), 0.9f};
      rnd_vertex_and_light(v, p);
      glLightfv(GL_LIGHT0, GL_POSITION, p); tri(v, nn, ONE, 0);
      float got = buf[(2*W+4)*4], t[3] = {p[0]-v[0], p[1]-v[1], p[2]-v[2]};
      volatile float dc = sqrtf(dot_c(t,t)), dn = sqrtf(dp3(t,t)), r = 1.0f/dn;
      float a[3] = {t[0]/dc, t[1]/dc, t[2]/dc}, b[3] = {t[0]*r, t[1]*r, t[2]*r};
      float old = dot_c(nn, a), new_ = dp3(nn, b);
      if (new_ >= 1 || old >= 1) continue;
      n++; o += old == got; w += new_ == got;
      if (old != new_ && shown++ < 2) printf("A v %a %a %a p %a %a %a n %a %a %a -> %a\n", v[0],v[1],v[2], p[0],p[1],p[2], nn[0],nn[1],nn[2], got);
    }
    report("A positional n.VP", o, w, n); }
  { int o=0, w=0, n=0, shown=0;
    /* M = [[1,1,0],[1,0,1],[0,1,1]]: (M^-1)^T = M^-1 = ½[[1,1,-1],[1,-1,1],[-1,1,1]], exact */
    float M[16] = {1,1,0,0, 1,0,1,0, 0,1,1,0, 0,0,0,1}, R[3][3] = {{.5f,.5f,-.5f},{.5f,-.5f,.5f},{-.5f,.5f,.5f}};
    for (int k=0;k<N;k++){
      lit_white_diffuse(); glEnable(GL_NORMALIZE);
      float p[4] = {0.6f*(rnd()-0.5f), 0.6f*(rnd()-0.5f), 1, 0};
      glLightfv(GL_LIGHT0, GL_POSITION, p);
      float l2 = dot_c(p,p), li = 1.0f/sqrtf(l2), vp[3] = {p[0]*li, p[1]*li, p[2]*li}; /* on the CPU */
      glLoadMatrixf(M);
      float q[3] = {0.4f*(rnd()-0.5f), 0.4f*(rnd()-0.5f), 1};
      float nn[3] = {q[0]+q[1], q[0]+q[2], q[1]+q[2]};
      for (int c=0;c<3;c++) nn[c] *= 0.7f + rnd();
      /* object positions whose eye positions (M·x) are the usual probe triangle */
      float e[3][3] = {{-90,-90,0},{90,-90,0},{12.5f,10,0}}, x[3][3];
      for (int i=0;i<3;i++) for (int c=0;c<3;c++) x[i][c] = dp3(R[c], e[i]);
      glBegin(GL_TRIANGLES); glNormal3f(0,0,1); glColor4f(0,0,0,1);
      glVertex3fv(x[0]); glVertex3fv(x[1]); glNormal3fv(nn); glColor4fv(ONE); glVertex3fv(x[2]);
      glEnd(); glFinish();
      float got = buf[(2*W+4)*4], res[2];
      for (int f=0; f<2; f++) {
        float (*d)(const float*,const float*) = f ? dp3 : dot_c, t[3];
        for (int i=0;i<3;i++) t[i] = d(R[i], nn);
        volatile float r = 1.0f/sqrtf(d(t,t)); float u[3] = {t[0]*r, t[1]*r, t[2]*r};
        res[f] = d(u, vp);
      }
      if (res[0] >= 1 || res[1] >= 1) continue;
      n++; o += res[0] == got; w += res[1] == got;
      if (res[0] != res[1] && shown++ < 2) printf("B p %a %a n %a %a %a -> %a\n", p[0],p[1], nn[0],nn[1],nn[2], got);
    }
    report("B normal transform + NORMALIZE", o, w, n); }
  { int o=0, w=0, n=0, shown=0;
    for (int k=0;k<N;k++){
      lit_white_diffuse();
      float k0 = rnd()*0.9f + 0.1f, k1 = rnd()*0.05f, k2 = rnd()*0.002f;
      glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, k0); glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, k1);
      glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, k2);
      float v[4], p[4], nn[3] = {0.2f*(rnd()-0.5f), 0.2f*(rnd()-0.5f), 0.9f};
      rnd_vertex_and_light(v, p);
      glLightfv(GL_LIGHT0, GL_POSITION, p); tri(v, nn, ONE, 0);
      float got = buf[(2*W+4)*4], t[3] = {p[0]-v[0], p[1]-v[1], p[2]-v[2]};
      volatile float d2 = dp3(t,t), d = sqrtf(d2), r = 1.0f/d;
      float u[3] = {t[0]*r, t[1]*r, t[2]*r}; volatile float nd = dp3(nn, u);
      volatile float a_old = 1.0f/((k0 + k1*d) + (k2*d)*d);
      float kv[3] = {k0,k1,k2}, dv[3] = {r*d, d, d2}; volatile float a_new = 1.0f/dp3(kv, dv);
      volatile float old = nd*a_old, new_ = nd*a_new;
      if (old >= 1 || new_ >= 1) continue;
      n++; o += old == got; w += new_ == got;
      if (old != new_ && shown++ < 2) printf("C v %a %a %a p %a %a %a n %a %a %a k %a %a %a -> %a\n", v[0],v[1],v[2], p[0],p[1],p[2], nn[0],nn[1],nn[2], k0,k1,k2, got);
    }
    report("C attenuation", o, w, n); }
  { int o=0, w=0, n=0, shown=0;
    for (int k=0;k<N;k++){
      reset_lighting(); glEnable(GL_LIGHT1);
      float sa[4], ma[4], md[4], ms[4], me[4], a0[4], d0[4], s0[4], a1[4], d1[4];
      float *cs[10] = {sa, ma, md, ms, me, a0, d0, s0, a1, d1}, ks[10] = {.3f,.8f,.8f,.5f,.1f,.2f,.5f,.3f,.2f,.5f};
      for (int i=0;i<10;i++) { cs[i][0] = ks[i]*rnd(); cs[i][1] = ks[i]*rnd(); cs[i][2] = ks[i]*rnd(); cs[i][3] = 1; }
      glLightModelfv(GL_LIGHT_MODEL_AMBIENT, sa);
      glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ma); glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, md);
      glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, ms); glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, me);
      glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0); /* spec factor 1 where n.VP > 0: no pow */
      glLightfv(GL_LIGHT0, GL_AMBIENT, a0); glLightfv(GL_LIGHT0, GL_DIFFUSE, d0); glLightfv(GL_LIGHT0, GL_SPECULAR, s0);
      glLightfv(GL_LIGHT1, GL_AMBIENT, a1); glLightfv(GL_LIGHT1, GL_DIFFUSE, d1); glLightfv(GL_LIGHT1, GL_SPECULAR, Z4);
      float p0[4] = {0.6f*(rnd()-0.5f), 0.6f*(rnd()-0.5f), 1, 0}, v[4], p1[4];
      glLightfv(GL_LIGHT0, GL_POSITION, p0);
      rnd_vertex_and_light(v, p1); glLightfv(GL_LIGHT1, GL_POSITION, p1);
      glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.02f);
      float nn[3] = {0.2f*(rnd()-0.5f), 0.2f*(rnd()-0.5f), 0.9f};
      tri(v, nn, ONE, 0);
      float *got = buf+(2*W+4)*4;
      float l2 = dot_c(p0,p0), li = 1.0f/sqrtf(l2), vp0[3] = {p0[0]*li, p0[1]*li, p0[2]*li};
      float nd0 = dp3(nn, vp0), t[3] = {p1[0]-v[0], p1[1]-v[1], p1[2]-v[2]};
      volatile float d2 = dp3(t,t), d = sqrtf(d2), r = 1.0f/d;
      float u[3] = {t[0]*r, t[1]*r, t[2]*r}; float nd1 = dp3(nn, u);
      float kv[3] = {1, 0.02f, 0}, dv[3] = {r*d, d, d2}; volatile float att = 1.0f/dp3(kv, dv);
      if (!(nd0 > 0 && nd1 > 0)) continue;
      int ok_old = 1, ok_new = 1, clamped = 0, differ = 0;
      for (int c=0;c<3;c++) {
        volatile float base = sa[c]*ma[c] + me[c];
        volatile float pa0 = a0[c]*ma[c], pd0 = d0[c]*md[c], ps0 = s0[c]*ms[c], pa1 = a1[c]*ma[c], pd1 = d1[c]*md[c];
        /* old: each light's ambient + diffuse added as one term, the specular summed apart */
        volatile float col = base, sp = 0, x = pa0 + pd0*nd0, y = pa1*att + pd1*(att*nd1);
        col = col + x; sp = sp + ps0; col = col + y; volatile float old = col + sp;
        /* new: ambient, diffuse, specular added to one running sum, light after light */
        volatile float s2 = base; s2 = s2 + pa0; s2 = s2 + pd0*nd0; s2 = s2 + ps0; s2 = s2 + pa1*att; s2 = s2 + pd1*(att*nd1);
        clamped |= old >= 1 || s2 >= 1; differ |= old != s2;
        ok_old &= old == got[c]; ok_new &= s2 == got[c];
      }
      if (clamped) continue;
      n++; o += ok_old; w += ok_new;
      if (differ && shown++ < 1) {
        printf("D v %a %a %a p0 %a %a p1 %a %a %a n %a %a %a -> %a %a %a\n", v[0],v[1],v[2], p0[0],p0[1], p1[0],p1[1],p1[2], nn[0],nn[1],nn[2], got[0],got[1],got[2]);
        for (int i=0;i<10;i++) printf("  colour %d: %a %a %a\n", i, cs[i][0], cs[i][1], cs[i][2]);
      }
    }
    report("D sum order", o, w, n); }
  return 0;
}
