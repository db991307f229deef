/* t14: RESCALE_NORMAL under a modelview of one glRotatef about a random axis (length
 * preserving for Mesa's matrix analysis), lit in eye space (a positional light): the stored
 * lit colour with RESCALE_NORMAL on and off. Prints how many cases the two are equal in, and
 * with a second argument each case: axis (3), angle, normal (3), colour off (3), colour on (3),
 * as bits.
 * For glimmer's test pipeline::rescale_normal_is_one_under_rotations (1,000 of 1,000 cases
 * equal with and without RESCALE_NORMAL when written: Mesa's factor is 1 there).
 * Build and run: gcc -O1 -ffp-contract=off -mfma t14.c -o /tmp/t14 -lOSMesa -lm && /tmp/t14 */
#include "h.h"
static unsigned seed = 777;
static float rnd(void){ seed = seed*1664525u + 1013904223u; return (float)(seed>>8)/(float)(1u<<24); }
static void draw(const float *m, const float *n){
  /* eye positions (-90,-90,0), (90,-90,0), (20,40,0) through the rotation's transpose */
  float e[3][3] = {{-90,-90,0},{90,-90,0},{20,40,0}};
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 3; i++) {
    double o[3];
    for (int r = 0; r < 3; r++) o[r] = (double)m[4*r+0]*e[i][0] + (double)m[4*r+1]*e[i][1] + (double)m[4*r+2]*e[i][2];
    if (i == 2) glNormal3fv(n); else glNormal3f(0,0,1);
    glVertex3f((float)o[0], (float)o[1], (float)o[2]);
  }
  glEnd(); glFinish();
}
int main(int argc, char **argv){
  init();
  int count = argc > 1 ? atoi(argv[1]) : 1000;
  int same = 0;
  for (int k = 0; k < count; k++) {
    reset(); glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    float p0[4] = {30, 50, 80, 1};
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, p0);
    float s[4] = {0.8f, 0.7f, 0.6f, 1}; glLightfv(GL_LIGHT0, GL_SPECULAR, s);
    float ms[4] = {0.5f, 0.5f, 0.5f, 1}; glMaterialfv(GL_FRONT, GL_SPECULAR, ms); glMaterialf(GL_FRONT, GL_SHININESS, 20);
    float axis[3] = {rnd()-0.5f, rnd()-0.5f, rnd()-0.5f}, ang = 360*rnd();
    glRotatef(ang, axis[0], axis[1], axis[2]);
    float m[16]; glGetFloatv(GL_MODELVIEW_MATRIX, m);
    float n[3] = {rnd()-0.5f, rnd()-0.5f, rnd()-0.5f};
    draw(m, n);
    float *got = buf + (2*W+4)*4; float off[3] = {got[0], got[1], got[2]};
    glClear(GL_COLOR_BUFFER_BIT); glEnable(GL_RESCALE_NORMAL);
    draw(m, n);
    float on[3] = {got[0], got[1], got[2]};
    glDisable(GL_RESCALE_NORMAL);
    if (!memcmp(on, off, sizeof on)) same++;
    float vals[13] = {axis[0], axis[1], axis[2], ang, n[0], n[1], n[2], off[0], off[1], off[2], on[0], on[1], on[2]};
    unsigned b[13]; memcpy(b, vals, sizeof b);
    if (argc > 2) { printf("["); for (int i = 0; i < 13; i++) printf("0x%08x%s", b[i], i < 12 ? ", " : ""); printf("],\n"); }
  }
  fprintf(stderr, "rescale on == off in %d of %d cases\n", same, count);
}
