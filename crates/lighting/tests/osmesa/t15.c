/* t15: fog (§3.10) in llvmpipe's fragment shader, from unlit flat triangles at one eye distance d in a GL_FLOAT
 * buffer (orthographic: the interpolated fog coordinate is d exactly): random fog modes, start/end,
 * densities, colours and fog colours. Counts the cases each formulation reproduces bit for bit: the
 * factor from Mesa's STATE_FOG_PARAMS_OPTIMIZED (LINEAR d·p0 + p1 unfused, EXP 2^(−d·p2), EXP2
 * 2^(−(d·p3)²) with gallivm's 2^x, its polynomial fused on an FMA CPU), clamped, and six forms of the
 * blend (fog·(1 − f) + c·f unfused reproduces all). Build and run:
 *   gcc -O1 -ffp-contract=off -mfma t15.c -o /tmp/t15 -lOSMesa -lm && /tmp/t15 */
#include "h.h"
static unsigned seed = 4242;
static float rnd(void){ seed = seed*1664525u + 1013904223u; return (float)(seed>>8)/(float)(1u<<24); }
static const double EXP2_POLY[6] = {1.0, 0.693153073200168932794, 0.240153617044375388211, 0.0558263180532956664775,
                                    0.00898934009049466391101, 0.00187757667519147912699};
static int fused = 1;
static float mad(float a, float b, float c){ if (fused) return fmaf(a, b, c); volatile float m = a*b; return m + c; }
static float poly(float x, const double *c, int n){
  volatile float x2 = x*x; float even = 0, odd = 0; int he = 0, ho = 0;
  for (int i = n; i--; ) { float ci = (float)c[i];
    if (i % 2 == 0) { even = he ? mad(x2, even, ci) : ci; he = 1; } else { odd = ho ? mad(x2, odd, ci) : ci; ho = 1; } }
  return mad(odd, x, even);
}
static float exp2_gallivm(float t){
  if (t > 128.0f) t = 128.0f;
  if (t < -126.99999f) t = -126.99999f;
  volatile float whole = floorf(t); volatile float frac = t - whole;
  unsigned sb = (unsigned)((int)whole + 127) << 23; float scale; memcpy(&scale, &sb, 4);
  return scale * poly(frac, EXP2_POLY, 6);
}
static float sat(float f){ return f < 0 ? 0 : (f > 1 ? 1 : f); }
int main(void){
  init();
  int nf = 0; int okf[3][2] = {{0}}; int okb[6] = {0}; int total = 0;
  for (int k = 0; k < 3000; k++) {
    reset();
    int mode = k % 3; GLenum modes[3] = {GL_LINEAR, GL_EXP, GL_EXP2};
    float start = rnd()*5, end = start + 0.5f + rnd()*10, density = rnd()*0.8f;
    float d = 0.2f + rnd()*12; /* eye distance */
    float c[4] = {rnd(), rnd(), rnd(), 1}, fc[4] = {rnd(), rnd(), rnd(), rnd()};
    glEnable(GL_FOG); glFogi(GL_FOG_MODE, modes[mode]); glFogf(GL_FOG_START, start); glFogf(GL_FOG_END, end);
    glFogf(GL_FOG_DENSITY, density); glFogfv(GL_FOG_COLOR, fc);
    float v[4] = {12, 20, -d, 1}, n[3] = {0,0,1};
    glBegin(GL_TRIANGLES); glColor4fv(c);
    glVertex3f(-90,-90,-d); glVertex3f(90,-90,-d); glVertex3f(v[0],v[1],v[2]); glEnd(); glFinish();
    float *got = buf + (2*W+4)*4;
    /* params */
    float p0 = (end == start) ? 1.0f : (float)(-1.0f / (end - start));
    float p1 = end * -p0;
    float p2 = (float)(density * M_LOG2E);
    float p3 = (float)(density * 1.201122408786449815);
    float fcand[2];
    for (fused = 0; fused < 2; fused++) {
      float f;
      if (mode == 0) f = mad(d, p0, p1);
      else if (mode == 1) { volatile float t = d * p2; f = exp2_gallivm(-t); }
      else { volatile float t = d * p3; volatile float t2 = t*t; f = exp2_gallivm(-t2); }
      fcand[fused] = sat(f);
    }
    /* try to explain channel results */
    total++;
    for (int fu = 0; fu < 2; fu++) {
      float f = fcand[fu]; int all = 1;
      for (int ch = 0; ch < 3; ch++) {
        volatile float omf = 1.0f - f; volatile float a = fc[ch]*omf; volatile float b = c[ch]*f; volatile float r = a + b;
        if (r != got[ch]) all = 0;
      }
      okf[mode][fu] += all;
    }
    /* blend variants with fused factor */
    float f = fcand[1];
    int ok6[6] = {1,1,1,1,1,1};
    for (int ch = 0; ch < 3; ch++) {
      float r[6];
      volatile float omf = 1.0f - f;
      volatile float a = fc[ch]*omf, b = c[ch]*f; r[0] = a + b;
      r[1] = fmaf(c[ch], f, fc[ch]*omf);
      r[2] = fmaf(fc[ch], omf, c[ch]*f);
      volatile float diff = c[ch] - fc[ch]; r[3] = fmaf(f, diff, fc[ch]);
      volatile float m = f*diff; r[4] = fc[ch] + m;
      volatile float diff2 = fc[ch] - c[ch]; r[5] = fmaf(omf, diff2, c[ch]);
      for (int q = 0; q < 6; q++) if (r[q] != got[ch]) ok6[q] = 0;
    }
    for (int q = 0; q < 6; q++) okb[q] += ok6[q];
    if (k < 3) printf("mode %d d %g f %g got %.9g %.9g %.9g %.9g c %g fc %g\n", mode, d, f, got[0], got[1], got[2], got[3], c[0], fc[0]);
  }
  for (int m = 0; m < 3; m++) printf("mode %d: factor unfused+blend(a*(1-f)+b*f) %d, fused %d (of %d)\n", m, okf[m][0], okf[m][1], total/3);
  printf("blend variants (fused factor): %d %d %d %d %d %d of %d\n", okb[0], okb[1], okb[2], okb[3], okb[4], okb[5], total);
  return 0;
}
