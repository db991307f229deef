/* draw_range_multi.c — glDrawRangeElements (GL 1.2) and glMultiDrawArrays / glMultiDrawElements (GL 1.4).
 * 128x64 image, 4x2 tiles of 32x32, identity matrices. Data: a 5x5 vertex grid over [-0.9,0.9]^2 with float
 * positions (x, y, 0), colours r=i/4, g=j/4, b=0.5 (unlit, smooth) and normals tilted (x*0.5, y*0.5, 1).
 * Tiles: 0 glDrawRangeElements(TRIANGLES, USHORT) over the grid; 1 glDrawRangeElements(QUADS, UBYTE) with a
 * start/end range tighter than [0,24] but containing every index; 2 glMultiDrawArrays(TRIANGLE_STRIP) of 4 row
 * strips (from a strip-ordered copy) plus a 0-count entry (a negative first reads outside the array in Mesa); 3 glMultiDrawArrays(QUADS) of two
 * 1-quad draws and one 2-quad draw (quads in separate draws); 4 glMultiDrawElements(TRIANGLES, UINT) of 3 index
 * lists; 5 glMultiDrawElements(QUAD_STRIP, USHORT) of 2 rows; 6 lit (LIGHT0 directional, colour material) with
 * normals, glDrawRangeElements(TRIANGLES, UINT); 7 a display list compiled with glDrawRangeElements +
 * glMultiDrawArrays, called after the colour array was changed (the list keeps the compile-time data).
 * draw_range_multi.txt: errors (one glGetError each) and MAX_ELEMENTS_VERTICES / INDICES; draw-call errors in
 * display lists (Mesa stores them in the list, with its own order and codes); client-state calls between
 * Begin and End. */
#define GL_GLEXT_PROTOTYPES
#include "../common.h"

#define N 5
static float pos[N * N][3], col[N * N][3], nrm[N * N][3];
static float strip_pos[(N - 1) * 2 * N][3], strip_col[(N - 1) * 2 * N][3];

static int id(int i, int j) { return j * N + i; }

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 128, 64);
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++) {
            int k = id(i, j);
            pos[k][0] = -0.9f + 1.8f * i / (N - 1);
            pos[k][1] = -0.9f + 1.8f * j / (N - 1);
            pos[k][2] = 0;
            col[k][0] = (float)i / (N - 1); col[k][1] = (float)j / (N - 1); col[k][2] = 0.5f;
            nrm[k][0] = pos[k][0] * 0.5f; nrm[k][1] = pos[k][1] * 0.5f; nrm[k][2] = 1;
        }
    /* strip-ordered copy: row j as (i, j), (i, j+1) pairs */
    int ns = 0;
    for (int j = 0; j < N - 1; j++)
        for (int i = 0; i < N; i++)
            for (int d = 0; d < 2; d++) {
                memcpy(strip_pos[ns], pos[id(i, j + d)], sizeof pos[0]);
                memcpy(strip_col[ns], col[id(i, j + d)], sizeof col[0]);
                ns++;
            }
    GLushort tri_s[(N - 1) * (N - 1) * 6];
    GLuint tri_i[(N - 1) * (N - 1) * 6];
    GLubyte quad_b[(N - 1) * (N - 1) * 4];
    int nt = 0, nq = 0;
    for (int j = 0; j < N - 1; j++)
        for (int i = 0; i < N - 1; i++) {
            int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
            GLuint t[6] = {a, b, d, b, c, d};
            for (int k = 0; k < 6; k++) { tri_s[nt] = t[k]; tri_i[nt] = t[k]; nt++; }
            quad_b[nq++] = a; quad_b[nq++] = b; quad_b[nq++] = c; quad_b[nq++] = d;
        }

    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glColorPointer(3, GL_FLOAT, 0, col);

    conf_tile(0, 0, 4, 2);
    glDrawRangeElements(GL_TRIANGLES, 0, N * N - 1, nt, GL_UNSIGNED_SHORT, tri_s);

    conf_tile(1, 0, 4, 2);
    /* the first 8 quads (rows 0 and 1) use indices 0..14 */
    glDrawRangeElements(GL_QUADS, 0, 14, 8 * 4, GL_UNSIGNED_BYTE, quad_b);
    /* the rest with an exact range */
    glDrawRangeElements(GL_QUADS, 10, 24, 8 * 4, GL_UNSIGNED_BYTE, quad_b + 32);

    conf_tile(2, 0, 4, 2);
    glVertexPointer(3, GL_FLOAT, 0, strip_pos);
    glColorPointer(3, GL_FLOAT, 0, strip_col);
    {
        GLint first[5] = {0, 10, 20, 5, 30};
        GLsizei count[5] = {10, 10, 10, 0, 10};
        glMultiDrawArrays(GL_TRIANGLE_STRIP, first, count, 5);
        glMultiDrawArrays(GL_TRIANGLE_STRIP, first, count, 0);
    }

    conf_tile(3, 0, 4, 2);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glColorPointer(3, GL_FLOAT, 0, col);
    {
        /* quads by vertex order need 4 consecutive vertices: use the quad-ordered positions */
        static float qpos[16 * 4][3], qcol[16 * 4][3];
        for (int q = 0; q < 16; q++)
            for (int k = 0; k < 4; k++) {
                memcpy(qpos[q * 4 + k], pos[quad_b[q * 4 + k]], sizeof pos[0]);
                memcpy(qcol[q * 4 + k], col[quad_b[q * 4 + k]], sizeof col[0]);
            }
        glVertexPointer(3, GL_FLOAT, 0, qpos);
        glColorPointer(3, GL_FLOAT, 0, qcol);
        GLint first[3] = {0, 20, 40};
        GLsizei count[3] = {4, 4, 8};
        glMultiDrawArrays(GL_QUADS, first, count, 3);
        glVertexPointer(3, GL_FLOAT, 0, pos);
        glColorPointer(3, GL_FLOAT, 0, col);
    }

    conf_tile(0, 1, 4, 2);
    {
        GLsizei count[3] = {12, 0, 18};
        const GLvoid *lists[3] = {tri_i, tri_i + 30, tri_i + 48};
        glMultiDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, lists, 3);
    }

    conf_tile(1, 1, 4, 2);
    {
        GLushort row0[2 * N], row2[2 * N];
        for (int i = 0; i < N; i++) {
            row0[2 * i] = id(i, 0); row0[2 * i + 1] = id(i, 1);
            row2[2 * i] = id(i, 2); row2[2 * i + 1] = id(i, 3);
        }
        GLsizei count[2] = {2 * N, 2 * N};
        const GLvoid *lists[2] = {row0, row2};
        glMultiDrawElements(GL_QUAD_STRIP, count, GL_UNSIGNED_SHORT, lists, 2);
    }

    conf_tile(2, 1, 4, 2);
    {
        GLfloat lp[] = {0.3f, 0.4f, 1, 0};
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glLightfv(GL_LIGHT0, GL_POSITION, lp);
        glEnable(GL_COLOR_MATERIAL);
        glEnableClientState(GL_NORMAL_ARRAY);
        glNormalPointer(GL_FLOAT, 0, nrm);
        glDrawRangeElements(GL_TRIANGLES, 0, N * N - 1, nt, GL_UNSIGNED_INT, tri_i);
        glDisableClientState(GL_NORMAL_ARRAY);
        glDisable(GL_COLOR_MATERIAL);
        glDisable(GL_LIGHTING);
    }

    conf_tile(3, 1, 4, 2);
    {
        GLuint list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        glDrawRangeElements(GL_TRIANGLES, 0, N * N - 1, 12, GL_UNSIGNED_SHORT, tri_s);
        glVertexPointer(3, GL_FLOAT, 0, strip_pos);
        glColorPointer(3, GL_FLOAT, 0, strip_col);
        GLint first[2] = {20, 30};
        GLsizei count[2] = {10, 10};
        glMultiDrawArrays(GL_TRIANGLE_STRIP, first, count, 2);
        glEndList();
        static float grey[(N - 1) * 2 * N][3];
        for (int k = 0; k < (N - 1) * 2 * N; k++) grey[k][0] = grey[k][1] = grey[k][2] = 0.5f;
        glColorPointer(3, GL_FLOAT, 0, grey);
        glCallList(list);
        glVertexPointer(3, GL_FLOAT, 0, pos);
        glColorPointer(3, GL_FLOAT, 0, col);
    }
    conf_check_errors("drawing");
    finish_and_write(conf_outdir, "draw_range_multi");

    report_open("draw_range_multi");
    GLint v;
    glGetIntegerv(GL_MAX_ELEMENTS_VERTICES, &v); report("MAX_ELEMENTS_VERTICES", "%d", v);
    glGetIntegerv(GL_MAX_ELEMENTS_INDICES, &v); report("MAX_ELEMENTS_INDICES", "%d", v);
    GLubyte idx[6] = {0, 1, 2, 0, 2, 3};
    glDrawRangeElements(GL_TRIANGLES, 0, 3, 6, GL_UNSIGNED_BYTE, idx); report_error("range ok");
    glDrawRangeElements(GL_TRIANGLES, 3, 0, 6, GL_UNSIGNED_BYTE, idx); report_error("range end < start");
    glDrawRangeElements(GL_TRIANGLES, 0, 3, -1, GL_UNSIGNED_BYTE, idx); report_error("range count -1");
    glDrawRangeElements(0x20, 3, 0, 6, GL_UNSIGNED_BYTE, idx); report_error("range bad mode, end < start");
    glDrawRangeElements(0x20, 0, 3, -1, GL_UNSIGNED_BYTE, idx); report_error("range bad mode, count -1");
    glDrawRangeElements(0x20, 0, 3, 6, GL_UNSIGNED_BYTE, idx); report_error("range bad mode");
    glDrawRangeElements(GL_TRIANGLES, 0, 3, 6, GL_FLOAT, idx); report_error("range type FLOAT");
    glDrawRangeElements(GL_TRIANGLES, 0, 3, 6, GL_BYTE, idx); report_error("range type BYTE");
    glDrawRangeElements(GL_TRIANGLES, 3, 0, 6, GL_FLOAT, idx); report_error("range type FLOAT, end < start");
    glDrawRangeElements(GL_TRIANGLES, 0, 3, 0, GL_UNSIGNED_BYTE, idx); report_error("range count 0");
    glDrawRangeElements(GL_TRIANGLES, 2, 2, 0, GL_UNSIGNED_BYTE, idx); report_error("range start == end");
    glDrawRangeElements(GL_TRIANGLES, (GLuint)-1, 3, 6, GL_UNSIGNED_BYTE, idx); report_error("range start 0xffffffff");
    glBegin(GL_POINTS); glDrawRangeElements(GL_TRIANGLES, 3, 0, 6, GL_UNSIGNED_BYTE, idx); glEnd();
    report_error("range inside Begin/End");
    glDrawElements(0x20, -1, GL_UNSIGNED_BYTE, idx); report_error("elements bad mode, count -1");
    glDrawElements(GL_TRIANGLES, -1, GL_FLOAT, idx); report_error("elements type FLOAT, count -1");
    glDrawArrays(0x20, 0, -1); report_error("arrays bad mode, count -1");
    GLint f[3] = {0, 1, -1};
    GLsizei n[3] = {3, -1, 4};
    const GLvoid *ii[3] = {idx, idx, idx};
    glMultiDrawArrays(GL_TRIANGLES, f, n, 0); report_error("multi arrays primcount 0");
    glMultiDrawArrays(GL_TRIANGLES, f, n, -1); report_error("multi arrays primcount -1");
    glMultiDrawArrays(GL_TRIANGLES, f, n, 1); report_error("multi arrays primcount 1");
    glMultiDrawArrays(GL_TRIANGLES, f, n, 2); report_error("multi arrays count -1");
    glMultiDrawArrays(0x20, f, n, 1); report_error("multi arrays bad mode");
    glMultiDrawArrays(0x20, f, n, -1); report_error("multi arrays bad mode, primcount -1");
    glMultiDrawArrays(0x20, f, n, 0); report_error("multi arrays bad mode, primcount 0");
    glMultiDrawArrays(0x20, f + 1, n + 1, 1); report_error("multi arrays bad mode, count -1");
    glMultiDrawArrays(GL_TRIANGLES, NULL, NULL, 0); report_error("multi arrays NULL, primcount 0");
    glBegin(GL_POINTS); glMultiDrawArrays(GL_TRIANGLES, f, n, 1); glEnd();
    report_error("multi arrays inside Begin/End");
    glMultiDrawElements(GL_TRIANGLES, n, GL_UNSIGNED_BYTE, ii, 0); report_error("multi elements primcount 0");
    glMultiDrawElements(GL_TRIANGLES, n, GL_UNSIGNED_BYTE, ii, -1); report_error("multi elements primcount -1");
    glMultiDrawElements(GL_TRIANGLES, n, GL_UNSIGNED_BYTE, ii, 1); report_error("multi elements primcount 1");
    glMultiDrawElements(GL_TRIANGLES, n, GL_UNSIGNED_BYTE, ii, 2); report_error("multi elements count -1");
    glMultiDrawElements(GL_TRIANGLES, n, GL_FLOAT, ii, 1); report_error("multi elements type FLOAT");
    glMultiDrawElements(GL_TRIANGLES, n, GL_FLOAT, ii, 0); report_error("multi elements type FLOAT, primcount 0");
    glMultiDrawElements(GL_TRIANGLES, n, GL_FLOAT, ii, -1); report_error("multi elements type FLOAT, primcount -1");
    glMultiDrawElements(0x20, n, GL_UNSIGNED_BYTE, ii, 1); report_error("multi elements bad mode");
    glMultiDrawElements(0x20, n + 1, GL_UNSIGNED_BYTE, ii, 1); report_error("multi elements bad mode, count -1");
    glMultiDrawElements(GL_TRIANGLES, n + 1, GL_FLOAT, ii, 1); report_error("multi elements type FLOAT, count -1");
    glMultiDrawElements(GL_TRIANGLES, n + 1, GL_UNSIGNED_BYTE, ii, 1); report_error("multi elements count -1 first");
    glBegin(GL_POINTS); glMultiDrawElements(GL_TRIANGLES, n, GL_UNSIGNED_BYTE, ii, 1); glEnd();
    report_error("multi elements inside Begin/End");
    /* draw-call errors while compiling a list: stored in the list, raised by glCallList */
    {
        struct { const char *name; int what; } cases[] = {
            {"list DrawArrays bad mode, count -1", 0}, {"list DrawArrays count -1", 1},
            {"list DrawElements bad mode, count -1", 2}, {"list DrawElements type FLOAT", 3},
            {"list DrawElements count -1, type FLOAT", 4},
            {"list DrawRangeElements end < start, bad mode", 5}, {"list DrawRangeElements end < start, type FLOAT", 6},
            {"list DrawRangeElements end < start", 7}, {"list DrawRangeElements type BYTE", 8},
            {"list MultiDrawArrays bad mode, primcount -1", 9}, {"list MultiDrawArrays primcount -1", 10},
            {"list MultiDrawArrays count -1", 11},
            {"list MultiDrawElements primcount -1, type FLOAT", 12}, {"list MultiDrawElements count -1, bad mode", 13},
            {"list MultiDrawElements bad mode", 14}, {"list MultiDrawElements type FLOAT", 15},
        };
        GLsizei neg_then_pos[2] = {-1, 3};
        GLuint dl = glGenLists(1);
        char key[96];
        for (unsigned k = 0; k < sizeof cases / sizeof cases[0]; k++) {
            glNewList(dl, GL_COMPILE);
            switch (cases[k].what) {
            case 0: glDrawArrays(0x20, 0, -1); break;
            case 1: glDrawArrays(GL_TRIANGLES, 0, -1); break;
            case 2: glDrawElements(0x20, -1, GL_UNSIGNED_BYTE, idx); break;
            case 3: glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, idx); break;
            case 4: glDrawElements(GL_TRIANGLES, -1, GL_FLOAT, idx); break;
            case 5: glDrawRangeElements(0x20, 3, 0, 6, GL_UNSIGNED_BYTE, idx); break;
            case 6: glDrawRangeElements(GL_TRIANGLES, 3, 0, 6, GL_FLOAT, idx); break;
            case 7: glDrawRangeElements(GL_TRIANGLES, 3, 0, 6, GL_UNSIGNED_BYTE, idx); break;
            case 8: glDrawRangeElements(GL_TRIANGLES, 0, 3, 6, GL_BYTE, idx); break;
            case 9: glMultiDrawArrays(0x20, f, n, -1); break;
            case 10: glMultiDrawArrays(GL_TRIANGLES, f, n, -1); break;
            case 11: glMultiDrawArrays(GL_TRIANGLES, f, n, 2); break;
            case 12: glMultiDrawElements(GL_TRIANGLES, n, GL_FLOAT, ii, -1); break;
            case 13: glMultiDrawElements(0x20, n + 1, GL_UNSIGNED_BYTE, ii, 1); break;
            case 14: glMultiDrawElements(0x20, neg_then_pos, GL_UNSIGNED_BYTE, ii, 2); break;
            case 15: glMultiDrawElements(GL_TRIANGLES, neg_then_pos, GL_FLOAT, ii, 2); break;
            }
            snprintf(key, sizeof key, "%s: at compile", cases[k].name); report_error(key);
            glEndList();
            glCallList(dl);
            snprintf(key, sizeof key, "%s: at glCallList", cases[k].name); report_error(key);
        }
        glNewList(dl, GL_COMPILE_AND_EXECUTE);
        glDrawArrays(GL_TRIANGLES, 0, -1);
        report_error("COMPILE_AND_EXECUTE DrawArrays count -1: at compile");
        glEndList();
        glCallList(dl); report_error("COMPILE_AND_EXECUTE DrawArrays count -1: at glCallList");
        glNewList(dl, GL_COMPILE_AND_EXECUTE);
        glBegin(GL_TRIANGLES);
        glDrawRangeElements(GL_TRIANGLES, 0, 3, 6, GL_UNSIGNED_BYTE, idx);
        glEnd();
        report_error("COMPILE_AND_EXECUTE DrawRangeElements inside Begin/End: at compile");
        glEndList();
        glCallList(dl); report_error("COMPILE_AND_EXECUTE DrawRangeElements inside Begin/End: at glCallList");
    }
    /* client-state calls between Begin and End (Mesa: INVALID_OPERATION, state unchanged) */
    {
        static const float d[8] = {0};
        GLint size;
        glBegin(GL_POINTS); glVertexPointer(2, GL_FLOAT, 0, d); glEnd(); report_error("glVertexPointer inside Begin/End");
        glBegin(GL_POINTS); glVertexPointer(7, GL_FLOAT, 0, d); glEnd(); report_error("glVertexPointer size 7 inside Begin/End");
        glGetIntegerv(GL_VERTEX_ARRAY_SIZE, &size); report("VERTEX_ARRAY_SIZE after Begin/End", "%d", size);
        glBegin(GL_POINTS); glNormalPointer(GL_FLOAT, 0, d); glEnd(); report_error("glNormalPointer inside Begin/End");
        glBegin(GL_POINTS); glColorPointer(3, GL_FLOAT, 0, d); glEnd(); report_error("glColorPointer inside Begin/End");
        glBegin(GL_POINTS); glIndexPointer(GL_FLOAT, 0, d); glEnd(); report_error("glIndexPointer inside Begin/End");
        glBegin(GL_POINTS); glEdgeFlagPointer(0, d); glEnd(); report_error("glEdgeFlagPointer inside Begin/End");
        glBegin(GL_POINTS); glDisableClientState(GL_VERTEX_ARRAY); glEnd(); report_error("glDisableClientState inside Begin/End");
        report("VERTEX_ARRAY after Begin/End", "%d", glIsEnabled(GL_VERTEX_ARRAY));
        glBegin(GL_POINTS); glEnableClientState(GL_NORMAL_ARRAY); glEnd(); report_error("glEnableClientState inside Begin/End");
        glBegin(GL_POINTS); glInterleavedArrays(GL_V2F, 0, d); glEnd(); report_error("glInterleavedArrays inside Begin/End");
        glBegin(GL_POINTS); glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS); glEnd(); report_error("glPushClientAttrib inside Begin/End");
        glBegin(GL_POINTS); glPopClientAttrib(); glEnd(); report_error("glPopClientAttrib inside Begin/End");
        GLint depth; glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &depth); report("CLIENT_ATTRIB_STACK_DEPTH", "%d", depth);
    }
    report_errors_drain("end");
    report_close();
    return 0;
}
