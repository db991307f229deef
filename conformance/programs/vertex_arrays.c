/* vertex_arrays.c — client vertex arrays.
 * 256x128 image, 4x2 tiles of 64x64, glOrtho(-1,1,-1,1,-10,10), lighting on (LIGHT0 directional (0.3,0.4,1,0),
 * colour material AMBIENT_AND_DIFFUSE on FRONT_AND_BACK, specular (0.4) shininess 10).
 * Data: a 6x6 vertex grid over [-0.9,0.9]^2 (36 vertices) in an interleaved struct {float pos[3]; float pad;
 * float nrm[3]; GLubyte col[4];} (stride 32), normals tilted (x*0.6, y*0.6, 1), colours r=i/5, g=j/5, b=0.6.
 * Tiles: 0 glDrawArrays(GL_TRIANGLE_STRIP) per row using glVertexPointer/glNormalPointer/glColorPointer with stride 32;
 * 1 glDrawElements(GL_QUADS, UNSIGNED_BYTE); 2 glDrawElements(GL_TRIANGLES, UNSIGNED_SHORT);
 * 3 glDrawElements(GL_TRIANGLES, UNSIGNED_INT) with float colours from a separate tightly packed array (stride 0);
 * 4 glInterleavedArrays(GL_C4UB_V3F), 5 glInterleavedArrays(GL_N3F_V3F) (colour array off: current colour used),
 * 6 glInterleavedArrays(GL_C4F_N3F_V3F), 7 glArrayElement inside glBegin(GL_QUADS)/glEnd, plus glDrawArrays(GL_POINTS)
 * with lighting off. vertex_arrays.txt: array state queries (sizes, types, strides, enables). */
#include "../common.h"
#include <stddef.h>

typedef struct { float pos[3]; float pad; float nrm[3]; GLubyte col[4]; } vtx;
#define N 6
static vtx v[N * N];
static float fcol[N * N][4];

static int id(int i, int j) { return j * N + i; }

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 256, 128);
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++) {
            vtx *p = &v[id(i, j)];
            p->pos[0] = -0.9f + 1.8f * i / (N - 1);
            p->pos[1] = -0.9f + 1.8f * j / (N - 1);
            p->pos[2] = 0;
            p->pad = 12345.0f;
            p->nrm[0] = p->pos[0] * 0.6f; p->nrm[1] = p->pos[1] * 0.6f; p->nrm[2] = 1;
            float l = sqrtf(p->nrm[0] * p->nrm[0] + p->nrm[1] * p->nrm[1] + 1);
            for (int k = 0; k < 3; k++) p->nrm[k] /= l;
            p->col[0] = (GLubyte)(255 * i / (N - 1)); p->col[1] = (GLubyte)(255 * j / (N - 1));
            p->col[2] = 153; p->col[3] = 255;
            fcol[id(i, j)][0] = 1.0f - (float)i / (N - 1); fcol[id(i, j)][1] = 0.5f;
            fcol[id(i, j)][2] = (float)j / (N - 1); fcol[id(i, j)][3] = 1;
        }
    GLubyte qb[(N - 1) * (N - 1) * 4];
    GLushort ts[(N - 1) * (N - 1) * 6];
    GLuint ti[(N - 1) * (N - 1) * 6];
    int nq = 0, nt = 0;
    for (int j = 0; j < N - 1; j++)
        for (int i = 0; i < N - 1; i++) {
            qb[nq++] = id(i, j); qb[nq++] = id(i + 1, j); qb[nq++] = id(i + 1, j + 1); qb[nq++] = id(i, j + 1);
            int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
            ts[nt] = a; ti[nt++] = a; ts[nt] = b; ti[nt++] = b; ts[nt] = d; ti[nt++] = d;
            ts[nt] = b; ti[nt++] = b; ts[nt] = c; ti[nt++] = c; ts[nt] = d; ti[nt++] = d;
        }

    glClearColor(0.05f, 0.05f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1, 1, -1, 1, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    GLfloat lp[] = {0.3f, 0.4f, 1, 0}, s[] = {0.4f, 0.4f, 0.4f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, lp);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, s);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 10);
    glEnable(GL_COLOR_MATERIAL);

    const int stride = sizeof(vtx);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, stride, v[0].pos);
    glNormalPointer(GL_FLOAT, stride, v[0].nrm);
    glColorPointer(4, GL_UNSIGNED_BYTE, stride, v[0].col);

    report_open("vertex_arrays");
    GLint iv;
    glGetIntegerv(GL_VERTEX_ARRAY_SIZE, &iv); report("VERTEX_ARRAY_SIZE", "%d", iv);
    glGetIntegerv(GL_VERTEX_ARRAY_TYPE, &iv); report("VERTEX_ARRAY_TYPE", "0x%04x", iv);
    glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, &iv); report("VERTEX_ARRAY_STRIDE", "%d", iv);
    glGetIntegerv(GL_NORMAL_ARRAY_TYPE, &iv); report("NORMAL_ARRAY_TYPE", "0x%04x", iv);
    glGetIntegerv(GL_NORMAL_ARRAY_STRIDE, &iv); report("NORMAL_ARRAY_STRIDE", "%d", iv);
    glGetIntegerv(GL_COLOR_ARRAY_SIZE, &iv); report("COLOR_ARRAY_SIZE", "%d", iv);
    glGetIntegerv(GL_COLOR_ARRAY_TYPE, &iv); report("COLOR_ARRAY_TYPE", "0x%04x", iv);
    report("IsEnabled VERTEX/NORMAL/COLOR/TEXCOORD_ARRAY", "%d %d %d %d", glIsEnabled(GL_VERTEX_ARRAY),
           glIsEnabled(GL_NORMAL_ARRAY), glIsEnabled(GL_COLOR_ARRAY), glIsEnabled(GL_TEXTURE_COORD_ARRAY));
    {
        GLvoid *ptr = NULL;
        glGetPointerv(GL_VERTEX_ARRAY_POINTER, &ptr);
        report("VERTEX_ARRAY_POINTER == &v[0].pos", "%d", ptr == (GLvoid *)v[0].pos);
    }

    conf_tile(0, 0, 4, 2);
    for (int j = 0; j < N - 1; j++) {
        /* rows j and j+1 as a strip: use a temporary index order via DrawElements? No: DrawArrays needs order,
         * so draw a strip per column pair using a reordered copy */
        static vtx strip[2 * N];
        for (int i = 0; i < N; i++) { strip[2 * i] = v[id(i, j + 1)]; strip[2 * i + 1] = v[id(i, j)]; }
        glVertexPointer(3, GL_FLOAT, stride, strip[0].pos);
        glNormalPointer(GL_FLOAT, stride, strip[0].nrm);
        glColorPointer(4, GL_UNSIGNED_BYTE, stride, strip[0].col);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 2 * N);
    }
    glVertexPointer(3, GL_FLOAT, stride, v[0].pos);
    glNormalPointer(GL_FLOAT, stride, v[0].nrm);
    glColorPointer(4, GL_UNSIGNED_BYTE, stride, v[0].col);

    conf_tile(1, 0, 4, 2);
    glDrawElements(GL_QUADS, nq, GL_UNSIGNED_BYTE, qb);
    conf_tile(2, 0, 4, 2);
    glDrawElements(GL_TRIANGLES, nt, GL_UNSIGNED_SHORT, ts);
    conf_tile(3, 0, 4, 2);
    glColorPointer(4, GL_FLOAT, 0, fcol);
    glDrawElements(GL_TRIANGLES, nt, GL_UNSIGNED_INT, ti);

    /* interleaved formats, built from the grid as quads */
    static struct { GLubyte c[4]; float p[3]; } c4ub[(N - 1) * (N - 1) * 4];
    static struct { float n[3]; float p[3]; } n3f[(N - 1) * (N - 1) * 4];
    static struct { float c[4]; float n[3]; float p[3]; } c4fn3f[(N - 1) * (N - 1) * 4];
    for (int k = 0; k < nq; k++) {
        const vtx *s0 = &v[qb[k]];
        memcpy(c4ub[k].c, s0->col, 4); memcpy(c4ub[k].p, s0->pos, 12);
        memcpy(n3f[k].n, s0->nrm, 12); memcpy(n3f[k].p, s0->pos, 12);
        memcpy(c4fn3f[k].c, fcol[qb[k]], 16); memcpy(c4fn3f[k].n, s0->nrm, 12); memcpy(c4fn3f[k].p, s0->pos, 12);
    }
    conf_tile(0, 1, 4, 2);
    glNormal3f(0, 0, 1);
    glInterleavedArrays(GL_C4UB_V3F, 0, c4ub);
    glDrawArrays(GL_QUADS, 0, nq);
    report("after C4UB_V3F: NORMAL_ARRAY enabled", "%d", glIsEnabled(GL_NORMAL_ARRAY));
    conf_tile(1, 1, 4, 2);
    glColor3f(0.9f, 0.4f, 0.2f);
    glInterleavedArrays(GL_N3F_V3F, 0, n3f);
    glDrawArrays(GL_QUADS, 0, nq);
    report("after N3F_V3F: COLOR_ARRAY enabled", "%d", glIsEnabled(GL_COLOR_ARRAY));
    conf_tile(2, 1, 4, 2);
    glInterleavedArrays(GL_C4F_N3F_V3F, 0, c4fn3f);
    glDrawArrays(GL_QUADS, 0, nq);
    glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, &iv); report("C4F_N3F_V3F VERTEX_ARRAY_STRIDE", "%d", iv);
    glGetIntegerv(GL_COLOR_ARRAY_STRIDE, &iv); report("C4F_N3F_V3F COLOR_ARRAY_STRIDE", "%d", iv);

    conf_tile(3, 1, 4, 2);
    glVertexPointer(3, GL_FLOAT, stride, v[0].pos);
    glNormalPointer(GL_FLOAT, stride, v[0].nrm);
    glColorPointer(4, GL_UNSIGNED_BYTE, stride, v[0].col);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glBegin(GL_QUADS);
    for (int k = 0; k < 8; k++) glArrayElement(qb[k]);
    glEnd();
    {   /* glArrayElement sets the current values (DrawArrays leaves them indeterminate, so no query after those) */
        GLfloat c[4];
        glGetFloatv(GL_CURRENT_COLOR, c);
        report_f("CURRENT_COLOR after glArrayElement", c, 4);
        glGetFloatv(GL_CURRENT_NORMAL, c);
        report_f("CURRENT_NORMAL after glArrayElement", c, 3);
    }
    glDisable(GL_LIGHTING);
    glTranslatef(0, 0.05f, 0);
    glDrawArrays(GL_POINTS, 0, N * N);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDrawArrays(GL_TRIANGLES, 0, -1);
    report_error("glDrawArrays count -1");
    glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, ti);
    report_error("glDrawElements type FLOAT");
    glDrawArrays(0x1234, 0, 3);
    report_error("glDrawArrays bad mode");
    finish_and_write(conf_outdir, "vertex_arrays");
    return 0;
}
