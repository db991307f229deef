/* t10: llvmpipe's pow, from the specular term stored exactly in a GL_FLOAT buffer: a directional
 * light (0, 0, 1, 0) on n = (0, 0, x) with white specular and shininess y stores x^y (ĥ = +z, made
 * on the CPU, so n·ĥ = x exactly). Counts the random cases reproduced bit for bit by gallivm's
 * pow (2^(y·log2 x), log2 of degree 4 and 2^x of degree 5 with constant term 1, polynomials
 * as even and odd halves) with its multiply-adds fused, and unfused, and by libm's powf; prints
 * the first cases for the lighting crate's pow tests.
 * Build and run (FMA as llvmpipe uses it on a CPU that has it):
 *   gcc -O1 -ffp-contract=off -mfma t10.c -o /tmp/t10 -lOSMesa -lm && /tmp/t10 */
#include "h.h"
static unsigned seed = 31337;
static float rnd(void){ seed = seed*1664525u + 1013904223u; return (float)(seed>>8)/(float)(1u<<24); }
static const double LOG2_POLY[5] = {2.88539009343309178325, 0.961791550404184197881, 0.577440339438736392009,
                                    0.403343858251329912514, 0.406718052498846252698};
static const double EXP2_POLY[6] = {1.0, 0.693153073200168932794, 0.240153617044375388211, 0.0558263180532956664775,
                                    0.00898934009049466391101, 0.00187757667519147912699};
static int fused;
static float mad(float a, float b, float c){ if (fused) return fmaf(a, b, c); volatile float m = a*b; return m + c; }
/* even and odd halves in x^2, Horner in each, then odd*x + even */
static float poly(float x, const double *c, int n){
  volatile float x2 = x*x; float even = 0, odd = 0; int have_even = 0, have_odd = 0;
  for (int i = n; i--; ) {
    float ci = (float)c[i];
    if (i % 2 == 0) { even = have_even ? mad(x2, even, ci) : ci; have_even = 1; }
    else { odd = have_odd ? mad(x2, odd, ci) : ci; have_odd = 1; }
  }
  return mad(odd, x, even);
}
static float log2_gallivm(float x){
  unsigned b; memcpy(&b, &x, 4);
  float e = (float)((int)((b & 0x7f800000u) >> 23) - 127);
  unsigned mb = (b & 0x007fffffu) | 0x3f800000u; float m; memcpy(&m, &mb, 4);
  volatile float num = m - 1.0f, den = m + 1.0f; volatile float y = num/den;
  return mad(y, poly(y*y, LOG2_POLY, 5), e);
}
static float exp2_gallivm(float t){
  if (t > 128.0f) t = 128.0f;
  if (t < -126.99999f) t = -126.99999f;
  volatile float whole = floorf(t); volatile float frac = t - whole;
  unsigned sb = (unsigned)((int)whole + 127) << 23; float scale; memcpy(&scale, &sb, 4);
  return scale * poly(frac, EXP2_POLY, 6);
}
int main(void){
  init();
  float zero[4] = {0,0,0,1}, one[4] = {1,1,1,1};
  int n = 0, ok[2] = {0, 0}, libm = 0;
  for (int k = 0; k < 3000; k++) {
    reset(); glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, zero); glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, zero);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, one);
    float y = 1 + 127*rnd(), x = 0.5f + 0.5f*rnd();
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, y);
    float p[4] = {0,0,1,0}; glLightfv(GL_LIGHT0, GL_POSITION, p);
    float nn[3] = {0,0,x}, v[4] = {12,20,0,1};
    tri(v, nn, one, 0);
    float got = buf[(2*W+4)*4];
    n++; libm += got == powf(x, y);
    for (fused = 0; fused < 2; fused++) {
      volatile float t = log2_gallivm(x) * y;
      ok[fused] += exp2_gallivm(t) == got;
    }
    if (k < 6) { unsigned a, b, c; memcpy(&a, &x, 4); memcpy(&b, &y, 4); memcpy(&c, &got, 4); printf("case 0x%08x 0x%08x 0x%08x  (%g^%g = %g)\n", a, b, c, x, y, got); }
  }
  printf("gallivm pow fused %d, unfused %d, powf %d of %d\n", ok[1], ok[0], libm, n);
  return 0;
}
