/* What the probes t11 and t12 compute the way llvmpipe's vertex program does (t9 and t10 measured
 * each step): its DP3 (x + (y + z)), C's normalisation of CPU-side directions, and gallivm's pow
 * with fused multiply-adds (build with -mfma -ffp-contract=off). */
static inline float dp3(const float*a,const float*b){ volatile float t=a[0]*b[0], u=a[1]*b[1], w=a[2]*b[2]; volatile float x=u+w; return t+x; }
static inline void normalize_c(const float *v, float *out){
  volatile float l2 = (v[0]*v[0] + v[1]*v[1]) + v[2]*v[2]; volatile float r = 1.0f/sqrtf(l2);
  for (int c=0;c<3;c++) out[c] = v[c]*r;
}
static const double LOG2_POLY[5] = {2.88539009343309178325, 0.961791550404184197881, 0.577440339438736392009,
                                    0.403343858251329912514, 0.406718052498846252698};
static const double EXP2_POLY[6] = {1.0, 0.693153073200168932794, 0.240153617044375388211, 0.0558263180532956664775,
                                    0.00898934009049466391101, 0.00187757667519147912699};
static inline float poly(float x, const double *c, int n){
  float x2 = x*x, even = 0, odd = 0; int he = 0, ho = 0;
  for (int i = n; i--; ) { float ci = (float)c[i];
    if (i % 2 == 0) { even = he ? fmaf(x2, even, ci) : ci; he = 1; } else { odd = ho ? fmaf(x2, odd, ci) : ci; ho = 1; } }
  return fmaf(odd, x, even);
}
static inline float pow_gallivm(float x, float y){
  unsigned b; memcpy(&b, &x, 4);
  float e = (float)((int)((b & 0x7f800000u) >> 23) - 127);
  unsigned mb = (b & 0x007fffffu) | 0x3f800000u; float m; memcpy(&m, &mb, 4);
  volatile float q = (m - 1.0f)/(m + 1.0f);
  float t = fmaf(q, poly(q*q, LOG2_POLY, 5), e) * y;
  if (t > 128) t = 128;
  if (t < -126.99999f) t = -126.99999f;
  float w = floorf(t); unsigned sb = (unsigned)((int)w + 127) << 23; float sc; memcpy(&sc, &sb, 4);
  return sc * poly(t - w, EXP2_POLY, 6);
}
