/* Renders a small command script with Mesa (OSMesa, llvmpipe) and writes each frame's
 * RGBA8 pixels (rows bottom-up, as OSMesa stores them) to stdout.
 *
 * The Rust tests in ../mesa_compare.rs run the same script through glimmer-raster.
 * Coordinates in the script are GL window coordinates; the projection is
 * glOrtho(0, W, 0, H, -1, 1) so object x, y equal window x, y, and object z is chosen so
 * that window z equals the script's z. A vertex is "x y z w r g b a sr sg sb": the
 * position is sent as (x*w, y*w, zo*w, w), so clip w = w and the perspective divide
 * gives back x, y.
 *
 * Commands (one per line):
 *   Y bits                depth buffer bits for the following S commands (default 24)
 *   S w h                 new w×h framebuffer, cleared to 0 colour, depth 1
 *   C r g b a             glClearColor + glClear(COLOR)
 *   K z                   glClearDepth + glClear(DEPTH)
 *   T v v v               triangle
 *   L width v v           line
 *   P size v              point
 *   B src dst             blend on with GLenum factors (decimal); "B 0 0" turns it off
 *   Z func write          depth test with GLenum func (decimal), 0 = off; depth mask
 *   M r g b a             colour mask (0/1)
 *   H flat colorsum       shade model flat (1) or smooth (0); colour sum on/off
 *   F                     glFinish and write the frame
 */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int W, H;
static unsigned char *buf;
static OSMesaContext ctx;

static void vertex(FILE *in)
{
    float x, y, z, w, c[4], s[3];
    if (fscanf(in, "%f %f %f %f %f %f %f %f %f %f %f", &x, &y, &z, &w, &c[0], &c[1], &c[2], &c[3],
               &s[0], &s[1], &s[2]) != 11) {
        fprintf(stderr, "bad vertex\n");
        exit(2);
    }
    glColor4f(c[0], c[1], c[2], c[3]);
    glSecondaryColor3f(s[0], s[1], s[2]);
    /* glOrtho(.., -1, 1): z_ndc = -zo; window z = (z_ndc + 1) / 2 */
    float zo = 1.0f - 2.0f * z;
    glVertex4f(x * w, y * w, zo * w, w);
}

int main(void)
{
    FILE *in = stdin;
    char cmd[8];
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx) {
        fprintf(stderr, "OSMesaCreateContextExt failed\n");
        return 1;
    }
    while (fscanf(in, "%7s", cmd) == 1) {
        switch (cmd[0]) {
        case 'Y': {
            int bits;
            if (fscanf(in, "%d", &bits) != 1) return 2;
            OSMesaDestroyContext(ctx);
            ctx = OSMesaCreateContextExt(OSMESA_RGBA, bits, 0, 0, NULL);
            if (!ctx) {
                fprintf(stderr, "OSMesaCreateContextExt(depth %d) failed\n", bits);
                return 1;
            }
            break;
        }
        case 'S':
            if (fscanf(in, "%d %d", &W, &H) != 2) return 2;
            free(buf);
            buf = calloc((size_t)W * H, 4);
            if (!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
                fprintf(stderr, "OSMesaMakeCurrent failed\n");
                return 1;
            }
            glViewport(0, 0, W, H);
            glMatrixMode(GL_PROJECTION);
            glLoadIdentity();
            glOrtho(0, W, 0, H, -1, 1);
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            glDisable(GL_DEPTH_TEST);
            glDisable(GL_BLEND);
            glDisable(GL_COLOR_SUM);
            glShadeModel(GL_SMOOTH);
            glColorMask(1, 1, 1, 1);
            glDepthMask(1);
            glClearColor(0, 0, 0, 0);
            glClearDepth(1.0);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            break;
        case 'C': {
            float c[4];
            if (fscanf(in, "%f %f %f %f", &c[0], &c[1], &c[2], &c[3]) != 4) return 2;
            glClearColor(c[0], c[1], c[2], c[3]);
            glClear(GL_COLOR_BUFFER_BIT);
            break;
        }
        case 'K': {
            double z;
            if (fscanf(in, "%lf", &z) != 1) return 2;
            glClearDepth(z);
            glClear(GL_DEPTH_BUFFER_BIT);
            break;
        }
        case 'T':
            glBegin(GL_TRIANGLES);
            vertex(in);
            vertex(in);
            vertex(in);
            glEnd();
            break;
        case 'L': {
            float wd;
            if (fscanf(in, "%f", &wd) != 1) return 2;
            glLineWidth(wd);
            glBegin(GL_LINES);
            vertex(in);
            vertex(in);
            glEnd();
            break;
        }
        case 'P': {
            float sz;
            if (fscanf(in, "%f", &sz) != 1) return 2;
            glPointSize(sz);
            glBegin(GL_POINTS);
            vertex(in);
            glEnd();
            break;
        }
        case 'B': {
            unsigned s, d;
            if (fscanf(in, "%u %u", &s, &d) != 2) return 2;
            if (s == 0 && d == 0) {
                glDisable(GL_BLEND);
            } else {
                glEnable(GL_BLEND);
                glBlendFunc(s, d);
            }
            break;
        }
        case 'Z': {
            unsigned f, m;
            if (fscanf(in, "%u %u", &f, &m) != 2) return 2;
            if (f == 0) {
                glDisable(GL_DEPTH_TEST);
            } else {
                glEnable(GL_DEPTH_TEST);
                glDepthFunc(f);
            }
            glDepthMask(m ? GL_TRUE : GL_FALSE);
            break;
        }
        case 'M': {
            int m[4];
            if (fscanf(in, "%d %d %d %d", &m[0], &m[1], &m[2], &m[3]) != 4) return 2;
            glColorMask(m[0], m[1], m[2], m[3]);
            break;
        }
        case 'H': {
            int flat, sum;
            if (fscanf(in, "%d %d", &flat, &sum) != 2) return 2;
            glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
            if (sum) glEnable(GL_COLOR_SUM); else glDisable(GL_COLOR_SUM);
            break;
        }
        case 'F':
            glFinish();
            fwrite(buf, 4, (size_t)W * H, stdout);
            break;
        default:
            fprintf(stderr, "unknown command %s\n", cmd);
            return 2;
        }
    }
    if (glGetError() != GL_NO_ERROR) {
        fprintf(stderr, "GL error\n");
        return 3;
    }
    OSMesaDestroyContext(ctx);
    return 0;
}
