/* tests/abi/entry_points.c — every family of entry points, with output that must be identical on Mesa
 * and on glimmer: current attributes after each glColor/glNormal/glIndex variant, points drawn through every
 * glVertex variant and every vertex-array type / index type / interleaved format, glRect variants,
 * glCallLists of every type, glReadPixels formats and types, client-state queries.
 * Prints text only (pixels as "x y r g b a" lines); the ABI test diffs Mesa's and glimmer's output. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 64
#define H 64
static unsigned char *buf;

static void color(const char *tag) {
    GLfloat c[4];
    glGetFloatv(GL_CURRENT_COLOR, c);
    printf("%s: color %.9g %.9g %.9g %.9g\n", tag, c[0], c[1], c[2], c[3]);
}
static void normal(const char *tag) {
    GLfloat n[3];
    glGetFloatv(GL_CURRENT_NORMAL, n);
    printf("%s: normal %.9g %.9g %.9g\n", tag, n[0], n[1], n[2]);
}
/* Print every pixel that differs from the clear colour, then clear. */
static void pixels(const char *tag) {
    glFinish();
    printf("[%s]\n", tag);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            unsigned char *p = buf + 4 * (y * W + x);
            if (p[0] | p[1] | p[2] | p[3])
                printf("  %d %d %d %d %d %d\n", x, y, p[0], p[1], p[2], p[3]);
        }
    glClear(GL_COLOR_BUFFER_BIT);
}
static void err(const char *tag) { printf("%s: error 0x%x\n", tag, glGetError()); }

int main(void)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    buf = calloc(W * H, 4);
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) return 1;
    glDisable(GL_DITHER);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);

    /* --- immediate-mode attribute conversions --- */
    GLbyte bv[4] = {-128, -1, 0, 127}; GLshort sv[4] = {-32768, -1, 1, 32767};
    GLint iv[4] = {-2147483647 - 1, -1, 1, 2147483647}; GLubyte ubv[4] = {0, 1, 128, 255};
    GLushort usv[4] = {0, 1, 32768, 65535}; GLuint uiv[4] = {0, 1, 2147483648u, 4294967295u};
    GLfloat fv[4] = {-0.5f, 0.25f, 1.5f, 0.75f}; GLdouble dv[4] = {0.1, 0.2, 0.3, 0.4};
    glColor3b(bv[0], bv[1], bv[2]); color("3b"); glColor4bv(bv); color("4bv");
    glColor3s(sv[0], sv[1], sv[2]); color("3s"); glColor4sv(sv); color("4sv");
    glColor3i(iv[0], iv[1], iv[2]); color("3i"); glColor4iv(iv); color("4iv");
    glColor3ub(ubv[1], ubv[2], ubv[3]); color("3ub"); glColor4ubv(ubv); color("4ubv");
    glColor3us(usv[1], usv[2], usv[3]); color("3us"); glColor4usv(usv); color("4usv");
    glColor3ui(uiv[1], uiv[2], uiv[3]); color("3ui"); glColor4uiv(uiv); color("4uiv");
    glColor3fv(fv); color("3fv"); glColor4f(fv[0], fv[1], fv[2], fv[3]); color("4f");
    glColor3d(dv[0], dv[1], dv[2]); color("3d"); glColor4dv(dv); color("4dv");
    glNormal3bv(bv); normal("3bv"); glNormal3s(sv[1], sv[2], sv[3]); normal("3s");
    glNormal3iv(iv + 1); normal("3iv"); glNormal3d(0.5, -0.25, 2); normal("3d"); glNormal3fv(fv); normal("3fv");
    GLfloat idx; glIndexi(7); glGetFloatv(GL_CURRENT_INDEX, &idx); printf("index %g\n", idx);
    glIndexub(200); glGetFloatv(GL_CURRENT_INDEX, &idx); printf("index %g\n", idx);
    glIndexd(2.5); glGetFloatv(GL_CURRENT_INDEX, &idx); printf("index %g\n", idx);
    GLboolean ef; glEdgeFlag(GL_FALSE); glGetBooleanv(GL_EDGE_FLAG, &ef); printf("edge %d\n", ef);
    glEdgeFlag(GL_TRUE);
    err("attributes");

    /* --- every glVertex variant: one point each, at pixel (2k+1, 1) ---
     * (glColor4f, not glColor3f: after a glColor3d, Mesa 22.3.6's glColor3f keeps the old alpha — a Mesa bug.) */
    glColor4f(1, 0.5f, 0.25f, 1);
    glBegin(GL_POINTS);
    int k = 0;
#define PX (2 * k + 1.5)
    { GLshort v[4] = {(GLshort)(2 * k + 1), 1, 0, 1}; glVertex2s(v[0], v[1]); k++; v[0] = 2 * k + 1; glVertex2sv(v); k++;
      v[0] = 2 * k + 1; glVertex3s(v[0], v[1], 0); k++; v[0] = 2 * k + 1; glVertex3sv(v); k++;
      v[0] = 2 * k + 1; glVertex4s(v[0], v[1], 0, 1); k++; v[0] = 2 * k + 1; glVertex4sv(v); k++; }
    { GLint v[4] = {2 * k + 1, 3, 0, 1}; glVertex2i(v[0], v[1]); k++; v[0] = 2 * k + 1; glVertex2iv(v); k++;
      v[0] = 2 * k + 1; glVertex3i(v[0], v[1], 0); k++; v[0] = 2 * k + 1; glVertex3iv(v); k++;
      v[0] = 2 * k + 1; glVertex4i(v[0], v[1], 0, 1); k++; v[0] = 2 * k + 1; glVertex4iv(v); k++; }
    { GLfloat v[4] = {PX, 5.5f, 0, 1}; glVertex2f(v[0], v[1]); k++; v[0] = PX; glVertex2fv(v); k++;
      v[0] = PX; glVertex3f(v[0], v[1], 0); k++; v[0] = PX; glVertex3fv(v); k++;
      v[0] = 2 * (PX); v[3] = 2; v[1] = 11; glVertex4f(v[0], v[1], 0, 2); k++; v[0] = 2 * (PX); glVertex4fv(v); k++; }
    { GLdouble v[4] = {PX, 7.5, 0, 1}; glVertex2d(v[0], v[1]); k++; v[0] = PX; glVertex2dv(v); k++;
      v[0] = PX; glVertex3d(v[0], v[1], 0); k++; v[0] = PX; glVertex3dv(v); k++;
      v[0] = PX; glVertex4d(v[0], v[1], 0, 1); k++; v[0] = PX; glVertex4dv(v); k++; }
    glEnd();
    pixels("glVertex variants");

    /* --- glRect variants --- */
    glColor4f(0.2f, 0.6f, 1, 1);
    glRects(1, 1, 3, 2); glRecti(5, 1, 7, 2); glRectf(9, 1, 11, 2); glRectd(13, 1, 15, 2);
    { GLshort a[2] = {1, 4}, b[2] = {3, 5}; glRectsv(a, b); } { GLint a[2] = {5, 4}, b[2] = {7, 5}; glRectiv(a, b); }
    { GLfloat a[2] = {9, 4}, b[2] = {11, 5}; glRectfv(a, b); } { GLdouble a[2] = {13, 4}, b[2] = {15, 5}; glRectdv(a, b); }
    pixels("glRect variants");

    /* --- vertex arrays: positions of every type and size --- */
    glEnableClientState(GL_VERTEX_ARRAY);
    glColor4f(1, 1, 1, 1);
    { GLshort p[8] = {1, 1, 3, 1, 5, 1, 7, 1}; glVertexPointer(2, GL_SHORT, 0, p); glDrawArrays(GL_POINTS, 0, 4); }
    { GLint p[12] = {1, 3, 0, 3, 3, 0, 5, 3, 0, 7, 3, 0}; glVertexPointer(3, GL_INT, 0, p); glDrawArrays(GL_POINTS, 1, 3); }
    { GLfloat p[16] = {3, 11, 0, 2, 7, 11, 0, 2, 11, 11, 0, 2, 15, 11, 0, 2}; glVertexPointer(4, GL_FLOAT, 0, p); glDrawArrays(GL_POINTS, 0, 4); }
    { GLdouble p[10] = {1.5, 7.5, 99, 3.5, 7.5, 99, 5.5, 7.5, 99, 0}; glVertexPointer(2, GL_DOUBLE, 3 * sizeof(GLdouble), p); glDrawArrays(GL_POINTS, 0, 3); }
    pixels("vertex array types");

    /* --- colour arrays of every type, size 3 and 4 (llvmpipe vertex-fetch conversions) --- */
    GLfloat pos[8] = {1.5f, 1.5f, 3.5f, 1.5f, 5.5f, 1.5f, 7.5f, 1.5f};
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glEnableClientState(GL_COLOR_ARRAY);
    const GLenum ctypes[8] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE};
    unsigned char raw[4 * 4 * 8];
    for (int t = 0; t < 8; t++) {
        for (int size = 3; size <= 4; size++) {
            for (int i = 0; i < 4 * size; i++) {
                double c = ((i * 37 + t * 11) % 23) / 22.0; /* 0..1 */
                switch (ctypes[t]) {
                case GL_BYTE: ((GLbyte *)raw)[i] = (GLbyte)(c * 254 - 127); break;
                case GL_UNSIGNED_BYTE: raw[i] = (GLubyte)(c * 255); break;
                case GL_SHORT: ((GLshort *)raw)[i] = (GLshort)(c * 65534 - 32767); break;
                case GL_UNSIGNED_SHORT: ((GLushort *)raw)[i] = (GLushort)(c * 65535); break;
                case GL_INT: ((GLint *)raw)[i] = (GLint)(c * 4294967294.0 - 2147483647.0); break;
                case GL_UNSIGNED_INT: ((GLuint *)raw)[i] = (GLuint)(c * 4294967295.0); break;
                case GL_FLOAT: ((GLfloat *)raw)[i] = (GLfloat)c; break;
                case GL_DOUBLE: ((GLdouble *)raw)[i] = c; break;
                }
            }
            glColorPointer(size, ctypes[t], 0, raw);
            glDrawArrays(GL_POINTS, 0, 4);
            char tag[64]; sprintf(tag, "colour array type 0x%x size %d", ctypes[t], size);
            pixels(tag);
            glBegin(GL_POINTS); glArrayElement(2); glEnd();
            color("  glArrayElement(2)");
            glClear(GL_COLOR_BUFFER_BIT);
        }
    }

    /* --- glDrawElements with each index type, strided colours --- */
    GLfloat cols[4][5] = {{1, 0, 0, 1, 9}, {0, 1, 0, 1, 9}, {0, 0, 1, 1, 9}, {1, 1, 0, 1, 9}};
    glColorPointer(4, GL_FLOAT, 5 * sizeof(GLfloat), cols);
    { GLubyte i[3] = {3, 1, 2}; glDrawElements(GL_POINTS, 3, GL_UNSIGNED_BYTE, i); pixels("elements ubyte"); }
    { GLushort i[2] = {2, 0}; glDrawElements(GL_POINTS, 2, GL_UNSIGNED_SHORT, i); pixels("elements ushort"); }
    { GLuint i[4] = {3, 3, 0, 1}; glDrawElements(GL_LINE_STRIP, 4, GL_UNSIGNED_INT, i); pixels("elements uint line strip"); }

    /* --- glInterleavedArrays, all 14 formats: 2 vertices each --- */
    const GLenum fmts[14] = {GL_V2F, GL_V3F, GL_C4UB_V2F, GL_C4UB_V3F, GL_C3F_V3F, GL_N3F_V3F, GL_C4F_N3F_V3F,
                             GL_T2F_V3F, GL_T4F_V4F, GL_T2F_C4UB_V3F, GL_T2F_C3F_V3F, GL_T2F_N3F_V3F,
                             GL_T2F_C4F_N3F_V3F, GL_T4F_C4F_N3F_V4F};
    for (int f = 0; f < 14; f++) {
        GLfloat data[2][16];
        memset(data, 0, sizeof data);
        for (int v = 0; v < 2; v++)
            for (int j = 0; j < 16; j++) data[v][j] = 0.1f * ((j + v * 3) % 10) + 0.05f;
        /* Put the positions where each format keeps them (last 2-4 floats) at pixel centres. */
        int nv = (fmts[f] == GL_V2F || fmts[f] == GL_C4UB_V2F) ? 2 : (fmts[f] == GL_T4F_V4F || fmts[f] == GL_T4F_C4F_N3F_V4F) ? 4 : 3;
        int stride_f = (fmts[f] == GL_V2F) ? 2 : (fmts[f] == GL_V3F) ? 3 : (fmts[f] == GL_C4UB_V2F) ? 3 : (fmts[f] == GL_C4UB_V3F) ? 4 :
                       (fmts[f] == GL_C3F_V3F || fmts[f] == GL_N3F_V3F) ? 6 : (fmts[f] == GL_C4F_N3F_V3F) ? 10 : (fmts[f] == GL_T2F_V3F) ? 5 :
                       (fmts[f] == GL_T4F_V4F) ? 8 : (fmts[f] == GL_T2F_C4UB_V3F) ? 6 : (fmts[f] == GL_T2F_C3F_V3F || fmts[f] == GL_T2F_N3F_V3F) ? 8 :
                       (fmts[f] == GL_T2F_C4F_N3F_V3F) ? 12 : 15;
        GLfloat packed[2 * 16];
        for (int v = 0; v < 2; v++) {
            memcpy(packed + v * stride_f, data[v], stride_f * sizeof(GLfloat));
            GLfloat *p = packed + v * stride_f + stride_f - nv;
            p[0] = 2.5f + 4 * v; p[1] = 2.5f + f; if (nv >= 3) p[2] = 0; if (nv == 4) p[3] = 1;
        }
        glInterleavedArrays(fmts[f], 0, packed);
        glColor4f(0.5f, 0.5f, 0.5f, 1);
        glDrawArrays(GL_POINTS, 0, 2);
        GLboolean c = glIsEnabled(GL_COLOR_ARRAY), n = glIsEnabled(GL_NORMAL_ARRAY), t = glIsEnabled(GL_TEXTURE_COORD_ARRAY);
        GLint s; glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, &s);
        printf("interleaved 0x%x: colour %d normal %d tex %d stride %d\n", fmts[f], c, n, t, s);
    }
    pixels("interleaved formats");
    glDisableClientState(GL_COLOR_ARRAY); glDisableClientState(GL_NORMAL_ARRAY); glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    err("arrays");

    /* --- display lists: glCallLists with every type --- */
    GLuint base = glGenLists(8);
    for (int i = 0; i < 8; i++) { glNewList(base + i, GL_COMPILE); glColor4f(i / 8.0f, 0, 0, 1); glEndList(); }
    glListBase(base);
    { GLbyte l[2] = {1, 2}; glCallLists(2, GL_BYTE, l); color("lists byte"); }
    { GLubyte l[1] = {3}; glCallLists(1, GL_UNSIGNED_BYTE, l); color("lists ubyte"); }
    { GLshort l[1] = {4}; glCallLists(1, GL_SHORT, l); color("lists short"); }
    { GLushort l[1] = {5}; glCallLists(1, GL_UNSIGNED_SHORT, l); color("lists ushort"); }
    { GLint l[1] = {6}; glCallLists(1, GL_INT, l); color("lists int"); }
    { GLuint l[1] = {7}; glCallLists(1, GL_UNSIGNED_INT, l); color("lists uint"); }
    { GLfloat l[1] = {1.0f}; glCallLists(1, GL_FLOAT, l); color("lists float"); }
    { GLubyte l[2] = {0, 2}; glCallLists(1, GL_2_BYTES, l); color("lists 2 bytes"); }
    { GLubyte l[3] = {0, 0, 3}; glCallLists(1, GL_3_BYTES, l); color("lists 3 bytes"); }
    { GLubyte l[4] = {0, 0, 0, 4}; glCallLists(1, GL_4_BYTES, l); color("lists 4 bytes"); }
    glListBase(base + 2);
    { GLbyte l[1] = {-1}; glCallLists(1, GL_BYTE, l); color("lists negative offset"); }
    err("lists");

    /* --- glReadPixels formats x types on a known image --- */
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(1, 0.5f, 0.25f, 0.125f);
    glBegin(GL_POINTS); glVertex2f(1.5f, 1.5f); glEnd();
    /* (Luminance only as UNSIGNED_BYTE / FLOAT: for integer types Mesa does not clamp R+G+B and overflows.) */
    const GLenum rf[9] = {GL_RGBA, GL_RGB, GL_BGRA, GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA};
    const GLenum rt[7] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT};
    for (int a = 0; a < 9; a++)
        for (int b = 0; b < 7; b++) {
            if (a >= 7 && rt[b] != GL_UNSIGNED_BYTE && rt[b] != GL_FLOAT) continue;
            unsigned char out[2 * 2 * 4 * 4 + 16];
            memset(out, 0xcd, sizeof out);
            glPixelStorei(GL_PACK_ALIGNMENT, 8);
            glReadPixels(1, 1, 2, 2, rf[a], rt[b], out);
            printf("read 0x%x 0x%x:", rf[a], rt[b]);
            for (unsigned i = 0; i < sizeof out; i++) printf(" %02x", out[i]);
            printf(" err 0x%x\n", glGetError());
        }
    glPixelStorei(GL_PACK_ALIGNMENT, 1); glPixelStorei(GL_PACK_ROW_LENGTH, 3); glPixelStorei(GL_PACK_SKIP_ROWS, 1); glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
    { unsigned char out[64]; memset(out, 0xcd, sizeof out); glReadPixels(0, 0, 2, 2, GL_RGB, GL_UNSIGNED_BYTE, out);
      printf("read packed:"); for (int i = 0; i < 40; i++) printf(" %02x", out[i]); printf("\n"); }
    { GLfloat d[4] = {-1, -1, -1, -1}; glReadPixels(0, 0, 2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, d); printf("depth %.9g %.9g %.9g\n", d[0], d[1], d[2]); }
    err("read pixels");

    /* --- client state queries --- */
    GLint q[4];
    const GLenum names[] = {GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_TYPE, GL_VERTEX_ARRAY_STRIDE, GL_COLOR_ARRAY_SIZE, GL_COLOR_ARRAY_TYPE,
                            GL_COLOR_ARRAY_STRIDE, GL_NORMAL_ARRAY_TYPE, GL_NORMAL_ARRAY_STRIDE, GL_TEXTURE_COORD_ARRAY_SIZE,
                            GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS, GL_UNPACK_ALIGNMENT,
                            GL_CLIENT_ATTRIB_STACK_DEPTH, GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, GL_VERTEX_ARRAY, GL_COLOR_ARRAY};
    for (unsigned i = 0; i < sizeof names / sizeof names[0]; i++) { q[0] = -7; glGetIntegerv(names[i], q); printf("get 0x%x = %d\n", names[i], q[0]); }
    err("queries");
    OSMesaDestroyContext(ctx);
    return 0;
}
