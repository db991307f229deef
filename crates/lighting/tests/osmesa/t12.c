/* t12: object-space lighting. One directional light, an infinite viewer and a modelview of
 * rotations and a translation (small_triangles' state): Mesa's _NeedEyeCoords is false, so it
 * lights in object space, with the light moved there on the CPU. Prints the lit colours of 24
 * normals (the provoking vertex of a flat triangle each, into a GL_FLOAT buffer) as bits:
 * normal x y z, colour r g b, for tests/mesa_choices.rs.
 * Build and run: gcc -O1 -ffp-contract=off -mfma t12.c -o /tmp/t12 -lOSMesa -lm && /tmp/t12 */
#include "h.h"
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
  return 0;
}
