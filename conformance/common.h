/* conformance/common.h — helpers shared by every conformance program and scene.
 *
 * Conventions (the harness, run.sh, relies on them):
 *   - argv[1] is the output directory (created by the harness). A program writes
 *     <name>.ppm (P6, top-down, RGB), for RGBA/BGRA buffers also <name>.pam
 *     (P7 RGB_ALPHA, top-down, includes alpha), and <name>.txt state reports.
 *   - GL_RENDERER goes to stderr, never into a .txt report (it differs by design).
 *   - Dithering is disabled right after MakeCurrent.
 *   - Only GL 1.0-1.3 core + GLU 1.3 calls + the OSMesa API.
 */
#ifndef CONF_COMMON_H
#define CONF_COMMON_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>

/* Description of the colour buffer bound by conf_make_current(); finish_and_write()
 * reads it directly (it does NOT go through glReadPixels). */
typedef struct {
    void *buf;
    int width, height;
    GLenum format;     /* OSMESA_RGBA, OSMESA_BGRA or OSMESA_RGB */
    int row_length;    /* pixels per row in memory (>= width) */
    int y_up;          /* 1: row 0 is the bottom (OSMesa default), 0: row 0 is the top */
} conf_image;

extern conf_image conf_cur;   /* the image finish_and_write() saves */
extern const char *conf_outdir;

/* Parse argv (argv[1] = output dir, required; exits with a usage message otherwise). */
void conf_init(int argc, char **argv);

/* OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL); exits on failure. */
OSMesaContext conf_create_context(void);

/* Allocate a zeroed RGBA8 buffer of w*h, make ctx current on it, glDisable(GL_DITHER),
 * set conf_cur, print GL_RENDERER to stderr (first time only). Returns the buffer. */
unsigned char *conf_make_current(OSMesaContext ctx, int w, int h);

/* Shorthand: conf_init + conf_create_context + conf_make_current + glViewport(0,0,w,h). */
OSMesaContext conf_begin(int argc, char **argv, int w, int h);

/* Make ctx current on an existing buffer of the given format (RGBA/BGRA/RGB, GL_UNSIGNED_BYTE),
 * disable dither and update conf_cur. Returns the OSMesaMakeCurrent result. */
int conf_make_current_fmt(OSMesaContext ctx, void *buf, GLenum format, int w, int h);

/* glFinish(), then write conf_cur as <outdir>/<name>.ppm (and .pam when the format has alpha). */
void finish_and_write(const char *outdir, const char *name);

/* ---- state reports: lines "key = values" in <outdir>/<name>.txt ---- */
void report_open(const char *name);        /* opens/creates (truncates) the report file */
void report_close(void);
void report(const char *key, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void report_f(const char *key, const GLfloat *v, int n);   /* %.6g each */
void report_d(const char *key, const GLdouble *v, int n);  /* %.6g each */
void report_i(const char *key, const GLint *v, int n);
void report_b(const char *key, const GLboolean *v, int n); /* TRUE/FALSE */
/* glGetError() by name; reads ONE error (call once per deliberate misuse). */
void report_error(const char *key);
/* Drain all pending errors; reports "<key> = <list>" (NO_ERROR if none). */
void report_errors_drain(const char *key);
const char *conf_error_name(GLenum e);

/* ---- small geometry helpers (deterministic) ---- */
/* n x n grid of GL_QUADS covering [x0,x1]x[y0,y1] at z, normal (0,0,1), CCW seen from +z. */
void conf_grid_quads(float x0, float y0, float x1, float y1, float z, int n);
/* Set a viewport tile: image split into cols x rows tiles, tile (c, r) with r=0 at the TOP. */
void conf_tile(int c, int r, int cols, int rows);
/* gluSphere(r, slices, stacks) with GLU_SMOOTH normals, GLU_FILL. */
void conf_sphere(double r, int slices, int stacks);
/* A sphere of latitude GL_QUAD_STRIPs with per-vertex normals, without GLU (libGLU 9.0.2's
 * gluSphere leaves the y of its south-pole normal uninitialised, so the colours drawn there
 * change from run to run when lighting makes them depend on it; valgrind shows it). */
void conf_strip_sphere(float r, int slices, int stacks);
/* A uniform float in [lo, hi) from the xorshift32 generator whose state is *state (advanced). */
float conf_uniform(unsigned *state, float lo, float hi);

/* Report under `key` the drawn pixels of the current w*h buffer (those whose depth is not the
 * cleared 1.0): "N pixels depth hXXXXXXXX colour hXXXXXXXX", FNV-1a hashes of each pixel's
 * 24-bit depth and index, and of its RGBA bytes (glReadPixels; a 24-bit depth buffer). */
void conf_report_covered(const char *key, int w, int h);

/* Report under `key` the drawn depths of the current w*h buffer (those not the cleared 1.0):
 * "N pixels hXXXXXXXX", an FNV-1a hash of each one's 24-bit depth (its four bytes) and index
 * (glReadPixels GL_DEPTH_COMPONENT / GL_UNSIGNED_INT; exact, not compared within 1e-6). */
void conf_report_depths(const char *key, int w, int h);
/* Report "<key> = <hash>": an FNV-1a hash (%08x) of the RGBA bytes glReadPixels reads of the
 * w x h rectangle at (x, y). */
void conf_report_rgba_hash(const char *key, int x, int y, int w, int h);

/* Square tiles of `size` pixels, `cols` to a row, numbered row by row from the top left.
 * conf_grid_tile: the viewport on tile `index`, its colour and depth cleared to `clear` (the
 * scissor test enabled for the clear only), then glOrtho(0, size, 0, size, -1, 1) and an
 * identity modelview (matrix mode MODELVIEW). conf_report_grid_tile: report "tile <index>" with
 * conf_report_rgba_hash of the tile. */
void conf_grid_tile(int index, int cols, int size, const GLfloat clear[4]);
void conf_report_grid_tile(int index, int cols, int size);

/* Drain errors and report them if any are pending (sanity: programs should be error-free). */
void conf_check_errors(const char *where);

#endif
