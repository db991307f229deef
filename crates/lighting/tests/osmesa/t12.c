/* t12: object-space lighting. One directional light, an infinite viewer and a modelview of
 * rotations and a translation (small_triangles' state): Mesa's _NeedEyeCoords is false, so it
 * lights in object space, with the light moved there on the CPU. Prints the lit colours of 24
 * normals (the provoking vertex of a flat triangle each, into a GL_FLOAT buffer) as bits:
 * normal x y z, colour r g b, for tests/mesa_choices.rs. Then the same with the light a spotlight
 * (cutoff 60°, random exponents, the spot direction near −VP): it counts the cases reproduced
 * by eye-space lighting (the spotlight makes Mesa light in eye space) and prints two of them.
 * Build and run: gcc -O1 -ffp-contract=off -mfma t12.c -o /tmp/t12 -lOSMesa -lm && /tmp/t12 */
#include "h.h"
#include "llvmpipe_math.h"
static unsigned seed = 99;
static float rnd(void){ seed = seed*1664525u + 1013904223u; return (float)(seed>>8)/(float)(1u<<24); }
int main(void){
  init();
  for (int k = 0; k < 24; k++) {
    float n[3] = {rnd() - 0.5f, rnd() - 0.5f, 0.6f + 0.4f*rnd()};
    reset();
    float p[4] = {0.5f, 0.8f, 1.0f, 0.0f}; glLightfv(GL_LIGHT0, GL_POSITION, p);
    float d[4] = {0.9f, 0.9f, 0.8f, 1}; glLightfv(GL_LIGHT0, GL_DIFFUSE, d);
    float md[4] = {0.3f, 0.6f, 0.9f, 1}; glMaterialfv(GL_FRONT, GL_DIFFUSE, md);
    float ms[4] = {0.4f, 0.4f, 0.4f, 1}; glMaterialfv(GL_FRONT, GL_SPECULAR, ms);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glTranslatef(0, 0, -2.6f); glRotatef(-35.0f, 1, 0, 0); glRotatef(20.0f, 0, 0, 1);
    /* object positions whose eye positions are the probe triangle: Rᵀ(e − t) */
    float M[16]; glGetFloatv(GL_MODELVIEW_MATRIX, M);
    float eye[3][3] = {{-90,-90,0},{90,-90,0},{12.5f,10,0}}, obj[3][3];
    for (int a = 0; a < 3; a++) {
      float t[3] = {eye[a][0]-M[12], eye[a][1]-M[13], eye[a][2]-M[14]};
      for (int c = 0; c < 3; c++) obj[a][c] = M[c*4+0]*t[0] + M[c*4+1]*t[1] + M[c*4+2]*t[2];
    }
    glBegin(GL_TRIANGLES); glNormal3f(0,0,1); glVertex3fv(obj[0]); glVertex3fv(obj[1]);
    glNormal3fv(n); glVertex3fv(obj[2]); glEnd(); glFinish();
    float *got = buf + (2*W+4)*4, vals[6] = {n[0], n[1], n[2], got[0], got[1], got[2]};
    unsigned b[6]; memcpy(b, vals, sizeof b);
    printf("[0x%08x, 0x%08x, 0x%08x, 0x%08x, 0x%08x, 0x%08x],\n", b[0], b[1], b[2], b[3], b[4], b[5]);
  }
  /* the spotlight: diffuse only, n·VP̂ · pow(−VP̂·ŝ, e) in eye space */
  int n = 0, eye_ok = 0, shown = 0; float Z4[4] = {0,0,0,1}, ONE[4] = {1,1,1,1};
  for (int k = 0; k < 2000; k++) {
    reset(); glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, Z4);
    glMaterialfv(GL_FRONT, GL_AMBIENT, Z4); glMaterialfv(GL_FRONT, GL_SPECULAR, Z4); glMaterialfv(GL_FRONT, GL_DIFFUSE, ONE);
    glLightfv(GL_LIGHT0, GL_AMBIENT, Z4); glLightfv(GL_LIGHT0, GL_DIFFUSE, ONE); glLightfv(GL_LIGHT0, GL_SPECULAR, Z4);
    float p[4] = {0.4f*(rnd()-0.5f), 0.4f*(rnd()-0.5f), 1, 0};
    float sd[3] = {-p[0] + 0.3f*(rnd()-0.5f), -p[1] + 0.3f*(rnd()-0.5f), -1};
    float e = 20*rnd();
    glLightfv(GL_LIGHT0, GL_POSITION, p); glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, sd);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 60); glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, e);
    glRotatef(-35.0f, 1, 0, 0); glRotatef(20.0f, 0, 0, 1);
    float M[16]; glGetFloatv(GL_MODELVIEW_MATRIX, M);
    float eye[3][3] = {{-90,-90,0},{90,-90,0},{12.5f,10,0}}, obj[3][3];
    for (int a = 0; a < 3; a++) for (int c = 0; c < 3; c++) obj[a][c] = M[c*4+0]*eye[a][0] + M[c*4+1]*eye[a][1] + M[c*4+2]*eye[a][2];
    float nn[3] = {0.1f, -0.2f, 0.95f};
    glBegin(GL_TRIANGLES); glNormal3f(0,0,1); glVertex3fv(obj[0]); glVertex3fv(obj[1]);
    glNormal3fv(nn); glVertex3fv(obj[2]); glEnd(); glFinish();
    float got = buf[(2*W+4)*4];
    float ne[3], vp[3], s1[3], s2[3];
    for (int r = 0; r < 3; r++) { float row[3] = {M[r], M[4+r], M[8+r]}; ne[r] = dp3(row, nn); }
    normalize_c(p, vp); normalize_c(sd, s1); normalize_c(s1, s2);
    float mvp[3] = {-vp[0], -vp[1], -vp[2]}, x = dp3(mvp, s2);
    volatile float o = dp3(ne, vp) * (x > 0.5f ? pow_gallivm(x, e) : 0.0f);
    n++; eye_ok += o == got;
    if (shown++ < 2) {
      float vals[7] = {p[0], p[1], sd[0], sd[1], e, got, 0}; unsigned b[7]; memcpy(b, vals, sizeof b);
      printf("spot p 0x%08x 0x%08x s 0x%08x 0x%08x e 0x%08x -> 0x%08x\n", b[0], b[1], b[2], b[3], b[4], b[5]);
    }
  }
  printf("spotlight: eye space %d of %d\n", eye_ok, n);
  return 0;
}
