/* t11: the spot cosine of llvmpipe's vertex program, from the diffuse term of a positional spot
 * light stored exactly in a GL_FLOAT buffer (n·VP̂ times gallivm's pow of the cosine, see t9 and
 * t10). Counts the random cases reproduced bit for bit with the spot direction normalised once
 * and twice on the CPU (C's order), and prints the first cases where the two differ.
 * Build and run: gcc -O1 -ffp-contract=off -mfma t11.c -o /tmp/t11 -lOSMesa -lm && /tmp/t11 */
#include "h.h"
#include "llvmpipe_math.h"
static unsigned seed = 777;
static float rnd(void){ seed = seed*1664525u + 1013904223u; return (float)(seed>>8)/(float)(1u<<24); }
int main(void){
  init(); int n = 0, ok[2] = {0, 0}, shown = 0; float Z4[4] = {0,0,0,1}, ONE[4] = {1,1,1,1};
  for (int k = 0; k < 3000; k++) {
    reset(); glDisable(GL_NORMALIZE); glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, Z4);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, Z4); glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, Z4);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, ONE);
    glLightfv(GL_LIGHT0, GL_AMBIENT, Z4); glLightfv(GL_LIGHT0, GL_DIFFUSE, ONE); glLightfv(GL_LIGHT0, GL_SPECULAR, Z4);
    float v[4] = {10 + 20*rnd(), 20 + 50*rnd(), -5 + 10*rnd(), 1};
    float p[4] = {v[0] + 40*(rnd()-0.5f), v[1] + 40*(rnd()-0.5f), v[2] + 20 + 30*rnd(), 1};
    float nn[3] = {0.2f*(rnd()-0.5f), 0.2f*(rnd()-0.5f), 0.9f};
    float sd[3] = {(v[0]-p[0]) + 10*(rnd()-0.5f), (v[1]-p[1]) + 10*(rnd()-0.5f), v[2]-p[2]};
    float e = 30*rnd();
    glLightfv(GL_LIGHT0, GL_POSITION, p); glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, sd);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 80); glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, e);
    tri(v, nn, ONE, 0);
    float got = buf[(2*W+4)*4], t[3] = {p[0]-v[0], p[1]-v[1], p[2]-v[2]};
    volatile float d = sqrtf(dp3(t, t)), r = 1.0f/d;
    float u[3] = {t[0]*r, t[1]*r, t[2]*r}, mu[3] = {-u[0], -u[1], -u[2]};
    float nd = dp3(nn, u), once[3], twice[3], res[2];
    normalize_c(sd, once); normalize_c(once, twice);
    for (int pass = 0; pass < 2; pass++) {
      float x = dp3(mu, pass ? twice : once);
      volatile float o = nd * (x > 0.17364818f ? pow_gallivm(x, e) : 0.0f);
      res[pass] = o;
    }
    if (res[0] >= 1 || res[1] >= 1 || nd <= 0) continue;
    n++; ok[0] += res[0] == got; ok[1] += res[1] == got;
    if (res[0] != res[1] && shown++ < 2) {
      unsigned a[16]; float vals[16] = {v[0],v[1],v[2], p[0],p[1],p[2], nn[0],nn[1],nn[2], sd[0],sd[1],sd[2], e, got};
      memcpy(a, vals, sizeof vals);
      printf("case v 0x%08x 0x%08x 0x%08x p 0x%08x 0x%08x 0x%08x n 0x%08x 0x%08x 0x%08x s 0x%08x 0x%08x 0x%08x e 0x%08x -> 0x%08x\n",
             a[0],a[1],a[2],a[3],a[4],a[5],a[6],a[7],a[8],a[9],a[10],a[11],a[12],a[13]);
    }
  }
  printf("spot direction normalised once %d, twice %d of %d\n", ok[0], ok[1], n);
  return 0;
}
