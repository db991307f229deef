/* small_triangles.c — setup-bound: one directional light on a 320 x 320-quad wavy height field
 * (204,800 triangles of about 2 pixels each) drawn with glDrawElements(GL_TRIANGLES, GL_UNSIGNED_INT)
 * from client vertex + normal arrays, 800x600. */
#include "bench.h"

#include <math.h>
#include <stdlib.h>

#define N 320
static float *pos, *nrm;
static unsigned *idx;

bench_scene scene_describe(const char *mode)
{
    bench_scene s = {mode ? NULL : "small_triangles", 800, 600};
    return s;
}

static float height(float x, float y)
{
    return 0.08f * sinf(7.0f * x) * cosf(5.0f * y) + 0.05f * sinf(13.0f * (x + y));
}

void scene_init(const char *mode)
{
    (void)mode;
    int nv = (N + 1) * (N + 1);
    pos = malloc(sizeof(float) * 3 * nv);
    nrm = malloc(sizeof(float) * 3 * nv);
    idx = malloc(sizeof(unsigned) * 6 * N * N);
    if (!pos || !nrm || !idx) exit(1);
    for (int j = 0; j <= N; j++)
        for (int i = 0; i <= N; i++) {
            int v = j * (N + 1) + i;
            float x = -1.0f + 2.0f * i / N, y = -1.0f + 2.0f * j / N, e = 1e-3f;
            float z = height(x, y);
            float dzdx = (height(x + e, y) - height(x - e, y)) / (2 * e);
            float dzdy = (height(x, y + e) - height(x, y - e)) / (2 * e);
            float l = sqrtf(dzdx * dzdx + dzdy * dzdy + 1);
            pos[3 * v] = x; pos[3 * v + 1] = y; pos[3 * v + 2] = z;
            nrm[3 * v] = -dzdx / l; nrm[3 * v + 1] = -dzdy / l; nrm[3 * v + 2] = 1 / l;
        }
    int k = 0;
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++) {
            unsigned a = j * (N + 1) + i, b = a + 1, c = a + N + 1, d = c + 1;
            idx[k++] = a; idx[k++] = b; idx[k++] = d;
            idx[k++] = a; idx[k++] = d; idx[k++] = c;
        }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 800.0 / 600.0, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    bench_light4(GL_LIGHT0, GL_POSITION, 0.5f, 0.8f, 1.0f, 0.0f);
    bench_light4(GL_LIGHT0, GL_DIFFUSE, 0.9f, 0.9f, 0.8f, 1);
    bench_material4(GL_FRONT, GL_DIFFUSE, 0.3f, 0.6f, 0.9f, 1);
    bench_material4(GL_FRONT, GL_SPECULAR, 0.4f, 0.4f, 0.4f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0, 0, 0, 1);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
}

void scene_frame(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glTranslatef(0, 0, -2.6f);
    glRotatef(-35.0f, 1, 0, 0);
    glRotatef(20.0f, 0, 0, 1);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glNormalPointer(GL_FLOAT, 0, nrm);
    glDrawElements(GL_TRIANGLES, 6 * N * N, GL_UNSIGNED_INT, idx);
    glPopMatrix();
}
