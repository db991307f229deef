/* Reference images from Mesa llvmpipe (OSMesa) for tests/mesa_e2e.rs.
 * Build: gcc -O1 gen_reference.c -o /tmp/gen_reference -lOSMesa && /tmp/gen_reference
 * Vertices are given in clip coordinates with identity matrices, so both sides start from
 * the same numbers. Output: <scene>.rgba, 64x64 RGBA8, rows bottom-up. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>

#define W 64
#define H 64
static unsigned char buf[W * H * 4];

static void save(const char *name) {
  glFinish();
  char path[256]; snprintf(path, sizeof path, "%s.rgba", name);
  FILE *f = fopen(path, "wb"); fwrite(buf, 1, sizeof buf, f); fclose(f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

static const float QUAD[4][4] = {{-0.9f,-0.8f,0,1},{0.85f,-0.9f,0,1},{0.9f,0.9f,0,1},{-0.8f,0.85f,0,1}};
static const float COL[4][3] = {{1,0,0},{0,1,0},{0,0,1},{1,1,1}};
/* v0 behind the near plane, v1 and v2 inside with different w. */
static const float NEAR_TRI[3][4] = {{-0.5f,-0.7f,-2.0f,1.0f},{1.6f,-1.2f,1.0f,2.0f},{0.1f,1.5f,0.5f,1.8f}};
/* Quad with vertex 1 right of x = w: goes through the draw pipeline. */
static const float SIDE_QUAD[4][4] = {{-0.9f,-0.8f,0,1},{1.4f,-0.9f,0,1},{0.9f,0.9f,0,1},{-0.8f,0.85f,0,1}};
static const float STRIP[8][4] = {{-0.9f,-0.9f,0,1},{-0.9f,0.9f,0,1},{-0.3f,-0.8f,0,1},{-0.35f,0.85f,0,1},
                                  {0.3f,-0.9f,0,1},{0.25f,0.9f,0,1},{0.9f,-0.85f,0,1},{0.95f,0.8f,0,1}};
static const float SCOL[8][3] = {{1,0,0},{0,1,0},{0,0,1},{1,1,0},{0,1,1},{1,0,1},{0.5f,0.5f,0.5f},{1,1,1}};

/* A CCW triangle, a CW triangle crossing the near plane, and a zero-area one. */
static const float TWO_SIDED[9][4] = {{-0.9f,-0.9f,0,1},{-0.1f,-0.9f,0,1},{-0.5f,-0.1f,0,1},
                                      {0.1f,-0.9f,-1.5f,1},{0.5f,0.2f,0.5f,1},{0.9f,-0.9f,0,1},
                                      {-0.9f,0.1f,0,1},{-0.5f,0.5f,0,1},{-0.1f,0.9f,0,1}};

/* Lines crossing the left plane, the near plane, and the top plane (with w != 1). */
static const float LINES[6][4] = {{-1.6f,-0.5f,0,1},{0.6f,0.3f,0,1},{0.2f,-0.8f,-1.8f,1},{-0.3f,0.6f,0.4f,1.5f},
                                  {0.5f,-0.2f,0.3f,1.2f},{0.9f,2.3f,0.1f,1.7f}};
/* Points inside near the edges, one just outside left, one beyond far. */
static const float POINTS[6][4] = {{-0.98f,0.0f,0,1},{-1.01f,0.5f,0,1},{0.97f,-0.97f,0,1},{0.0f,0.99f,0,1},
                                   {0.3f,0.3f,1.2f,1},{0.5f,-0.5f,0.9f,1}};

int main(void) {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) return 1;
  glViewport(0, 0, W, H);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  glBegin(GL_QUADS); for (int i = 0; i < 4; i++) { glColor3fv(COL[i]); glVertex4fv(QUAD[i]); } glEnd();
  save("quad_smooth_arrays");
  { GLuint l = glGenLists(1); glNewList(l, GL_COMPILE);
    glBegin(GL_QUADS); for (int i = 0; i < 4; i++) { glColor3fv(COL[i]); glVertex4fv(QUAD[i]); } glEnd();
    glEndList(); glCallList(l); save("quad_smooth_indexed"); }
  glBegin(GL_TRIANGLES); for (int i = 0; i < 3; i++) { glColor3fv(COL[i]); glVertex4fv(NEAR_TRI[i]); } glEnd();
  save("near_clipped_triangle");
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glBegin(GL_TRIANGLES); for (int i = 0; i < 3; i++) { glColor3fv(COL[i]); glVertex4fv(NEAR_TRI[i]); } glEnd();
  save("near_clipped_triangle_lines");
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glBegin(GL_QUADS); for (int i = 0; i < 4; i++) { glColor3fv(COL[i]); glVertex4fv(SIDE_QUAD[i]); } glEnd();
  save("side_clipped_quad");
  glShadeModel(GL_FLAT);
  glBegin(GL_QUAD_STRIP); for (int i = 0; i < 8; i++) { glColor3fv(SCOL[i]); glVertex4fv(STRIP[i]); } glEnd();
  save("quad_strip_flat");
  glBegin(GL_POLYGON); for (int i = 0; i < 4; i++) { glColor3fv(COL[i]); glVertex4fv(QUAD[i]); } glEnd();
  save("polygon_flat");
  glShadeModel(GL_SMOOTH);
  glBegin(GL_TRIANGLE_STRIP); for (int i = 0; i < 8; i++) { glColor3fv(SCOL[i]); glVertex4fv(STRIP[i]); } glEnd();
  save("triangle_strip_smooth");
  glShadeModel(GL_SMOOTH);

  for (int wide = 0; wide < 2; wide++) {
    glLineWidth(wide ? 3.0f : 1.0f);
    glBegin(GL_LINES); for (int i = 0; i < 6; i++) { glColor3fv(SCOL[i]); glVertex4fv(LINES[i]); } glEnd();
    save(wide ? "clipped_lines_wide" : "clipped_lines");
  }
  glLineWidth(1.0f);
  glPointSize(5.0f);
  glBegin(GL_POINTS); for (int i = 0; i < 6; i++) { glColor3fv(SCOL[i]); glVertex4fv(POINTS[i]); } glEnd();
  save("points_near_edges");
  glPointSize(1.0f);

  glShadeModel(GL_FLAT);
  glBegin(GL_QUADS); for (int i = 0; i < 4; i++) { glColor3fv(COL[i]); glVertex4fv(QUAD[i]); } glEnd();
  save("quad_flat_arrays");
  glShadeModel(GL_SMOOTH);
  glPolygonMode(GL_FRONT, GL_LINE); glPolygonMode(GL_BACK, GL_POINT); glPointSize(3.0f);
  glBegin(GL_QUADS); for (int i = 0; i < 4; i++) { glColor3fv(COL[i]); glVertex4fv(SIDE_QUAD[i]); } glEnd();
  glBegin(GL_TRIANGLE_STRIP); for (int i = 0; i < 8; i++) { glColor3fv(SCOL[i]); glVertex4fv(STRIP[i]); } glEnd();
  save("front_line_back_point");
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL); glPointSize(1.0f);
  /* The strip is clockwise, the quad counter-clockwise: only the quad survives. */
  glEnable(GL_CULL_FACE); glCullFace(GL_BACK);
  glBegin(GL_TRIANGLE_STRIP); for (int i = 0; i < 8; i++) { glColor3fv(SCOL[i]); glVertex4fv(STRIP[i]); } glEnd();
  glBegin(GL_QUADS); for (int i = 0; i < 4; i++) { glColor3fv(COL[i]); glVertex4fv(QUAD[i]); } glEnd();
  glFrontFace(GL_CW); glCullFace(GL_FRONT);
  glBegin(GL_TRIANGLE_STRIP); for (int i = 0; i < 8; i++) { glColor3fv(SCOL[i]); glVertex4fv(STRIP[i]); } glEnd();
  glFrontFace(GL_CCW); glDisable(GL_CULL_FACE);
  save("cull_back");

  /* Edge flags: vertex 1 of the quad and vertex 2 of the polygon start hidden edges. */
  glPolygonMode(GL_FRONT, GL_LINE); glPolygonMode(GL_BACK, GL_POINT); glPointSize(3.0f);
  glBegin(GL_QUADS);
  for (int i = 0; i < 4; i++) { glEdgeFlag(i != 1); glColor3fv(COL[i]); glVertex4fv(SIDE_QUAD[i]); }
  glEnd();
  glBegin(GL_POLYGON);
  for (int i = 0; i < 8; i += 2) { glEdgeFlag(i != 4); glColor3fv(SCOL[i]); glVertex4fv(STRIP[i]); }
  glEnd();
  glEdgeFlag(GL_TRUE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL); glPointSize(1.0f);
  save("edge_flags");

  /* A self-overlapping quad-strip quad, blended: shows the order of its two triangles. */
  { static const float P[4][4] = {{0,0,0,1},{0.9f,0,0,1},{0,0.9f,0,1},{-0.5f,0.5f,0,1}};
    static const float C[4][4] = {{1,0,0,0.5f},{1,0,0,0.5f},{0,0,1,0.5f},{0,1,0,0.5f}};
    glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBegin(GL_QUAD_STRIP); for (int i = 0; i < 4; i++) { glColor4fv(C[i]); glVertex4fv(P[i]); } glEnd();
    glDisable(GL_BLEND);
    save("quad_strip_overlap_blend"); }

  /* Two-sided lighting with ambient-only materials: front colour (1,0,0,1), back (0,0,1,1). */
  { GLfloat red[4] = {1,0,0,1}, blue[4] = {0,0,1,1}, black[4] = {0,0,0,1}, one[4] = {1,1,1,1};
    glEnable(GL_LIGHTING); glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1); glLightModelfv(GL_LIGHT_MODEL_AMBIENT, one);
    glMaterialfv(GL_FRONT, GL_AMBIENT, red); glMaterialfv(GL_BACK, GL_AMBIENT, blue);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, black); glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, black);
    glNormal3f(0, 0, 1);
    for (int pass = 0; pass < 2; pass++) {
      if (pass) glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
      glBegin(GL_TRIANGLES);
      for (int i = 0; i < 9; i++) glVertex4fv(TWO_SIDED[i]);
      glEnd();
      save(pass ? "two_sided_lines" : "two_sided_fill");
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_LIGHTING); }
  return 0;
}
