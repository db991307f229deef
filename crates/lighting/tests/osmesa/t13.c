/* t13: two-sided lighting's back colours and COLOR_MATERIAL (AMBIENT_AND_DIFFUSE on both faces),
 * with a directional and an attenuated positional light and random materials, shininess and
 * current colours. MODE bits: 1 two-sided, 2 COLOR_MATERIAL, 4 the normal facing away, 8 the
 * triangle drawn clockwise (its back face seen). Prints one line per case, as bits: vertex (3),
 * light 0 x y, light 1 x y z, normal (3), colour (3), the stored lit colour (3), then front
 * ambient (3), diffuse (4), specular (3), back ambient, diffuse, specular, front and back
 * shininess, for tests/mesa_choices.rs (modes 9 and 11 there; all 3,000 cases of modes 0, 1,
 * 2, 3, 9, 11 and 13 reproduced bit for bit when this probe was written).
 * Build and run: gcc -O1 -ffp-contract=off -mfma t13.c -o /tmp/t13 -lOSMesa -lm && /tmp/t13 11 */
#include "h.h"
static unsigned seed = 5150;
static float rnd(void){ seed = seed*1664525u + 1013904223u; return (float)(seed>>8)/(float)(1u<<24); }
int main(int argc, char **argv){
  int mode = atoi(argv[1]);
  init();
  int count = argc > 2 ? atoi(argv[2]) : 3000;
  for (int k = 0; k < count; k++) {
    reset(); glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_LIGHT1);
    float p0[4] = {0.4f*(rnd()-0.5f), 0.4f*(rnd()-0.5f), 1, 0};
    float v[4] = {10 + 20*rnd(), 20 + 50*rnd(), -5 + 10*rnd(), 1};
    float p1[4] = {v[0] + 40*(rnd()-0.5f), v[1] + 40*(rnd()-0.5f), v[2] + 20 + 30*rnd(), 1};
    glLightfv(GL_LIGHT0, GL_POSITION, p0); glLightfv(GL_LIGHT1, GL_POSITION, p1);
    float d1[4] = {0.6f, 0.5f, 0.4f, 1}; glLightfv(GL_LIGHT1, GL_DIFFUSE, d1); glLightfv(GL_LIGHT1, GL_SPECULAR, d1);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.01f);
    float fa[4] = {0.3f*rnd(), 0.3f*rnd(), 0.3f*rnd(), 1}, fd[4] = {rnd(), rnd(), rnd(), 0.7f}, fs[4] = {0.5f*rnd(), 0.5f*rnd(), 0.5f*rnd(), 1};
    float ba[4] = {0.3f*rnd(), 0.3f*rnd(), 0.3f*rnd(), 1}, bd[4] = {rnd(), rnd(), rnd(), 0.4f}, bs[4] = {0.5f*rnd(), 0.5f*rnd(), 0.5f*rnd(), 1};
    glMaterialfv(GL_FRONT, GL_AMBIENT, fa); glMaterialfv(GL_FRONT, GL_DIFFUSE, fd); glMaterialfv(GL_FRONT, GL_SPECULAR, fs); glMaterialf(GL_FRONT, GL_SHININESS, 10 + 50*rnd());
    glMaterialfv(GL_BACK, GL_AMBIENT, ba); glMaterialfv(GL_BACK, GL_DIFFUSE, bd); glMaterialfv(GL_BACK, GL_SPECULAR, bs); glMaterialf(GL_BACK, GL_SHININESS, 5 + 30*rnd());
    float col[4] = {rnd(), rnd(), rnd(), 1};
    if (mode & 1) glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    if (mode & 2) { glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE); glEnable(GL_COLOR_MATERIAL); }
    float n[3] = {0.3f*(rnd()-0.5f), 0.3f*(rnd()-0.5f), (mode & 4) ? -0.9f : 0.9f};
    tri(v, n, col, (mode & 8) ? 1 : 0);
    float *got = buf + (2*W+4)*4;
    float vals[17] = {v[0],v[1],v[2], p0[0],p0[1], p1[0],p1[1],p1[2], n[0],n[1],n[2], col[0],col[1],col[2], got[0],got[1],got[2]};
    unsigned b[17]; memcpy(b, vals, sizeof b);
    printf("[");
    for (int i=0;i<17;i++) printf("0x%08x, ", b[i]);
    float mats[22] = {fa[0],fa[1],fa[2], fd[0],fd[1],fd[2],fd[3], fs[0],fs[1],fs[2], ba[0],ba[1],ba[2], bd[0],bd[1],bd[2],bd[3], bs[0],bs[1],bs[2], 0, 0};
    GLfloat sh[2]; glGetMaterialfv(GL_FRONT, GL_SHININESS, &sh[0]); glGetMaterialfv(GL_BACK, GL_SHININESS, &sh[1]);
    mats[20] = sh[0]; mats[21] = sh[1];
    unsigned mb[22]; memcpy(mb, mats, sizeof mb);
    for (int i=0;i<22;i++) printf("0x%08x%s", mb[i], i < 21 ? ", " : "");
    printf("],\n");
  }
}
