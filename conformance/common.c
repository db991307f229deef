/* conformance/common.c — see common.h. */
#include "common.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

conf_image conf_cur;
const char *conf_outdir = ".";
static FILE *report_fp;
static int renderer_printed;

void conf_init(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s OUTDIR\n", argc > 0 ? argv[0] : "prog");
        exit(2);
    }
    conf_outdir = argv[1];
}

OSMesaContext conf_create_context(void)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx) {
        fprintf(stderr, "OSMesaCreateContextExt failed\n");
        exit(1);
    }
    return ctx;
}

static void after_make_current(void)
{
    glDisable(GL_DITHER);
    if (!renderer_printed) {
        const GLubyte *r = glGetString(GL_RENDERER);
        const GLubyte *v = glGetString(GL_VERSION);
        fprintf(stderr, "GL_RENDERER = %s\nGL_VERSION = %s\n",
                r ? (const char *)r : "(null)", v ? (const char *)v : "(null)");
        renderer_printed = 1;
    }
}

int conf_make_current_fmt(OSMesaContext ctx, void *buf, GLenum format, int w, int h)
{
    if (!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "OSMesaMakeCurrent failed\n");
        return 0;
    }
    conf_cur.buf = buf;
    conf_cur.width = w;
    conf_cur.height = h;
    conf_cur.format = format;
    conf_cur.row_length = w;
    conf_cur.y_up = 1;
    after_make_current();
    return 1;
}

unsigned char *conf_make_current(OSMesaContext ctx, int w, int h)
{
    unsigned char *buf = calloc((size_t)w * h, 4);
    if (!buf) {
        fprintf(stderr, "out of memory\n");
        exit(1);
    }
    if (!conf_make_current_fmt(ctx, buf, OSMESA_RGBA, w, h))
        exit(1);
    return buf;
}

OSMesaContext conf_begin(int argc, char **argv, int w, int h)
{
    conf_init(argc, argv);
    OSMesaContext ctx = conf_create_context();
    conf_make_current(ctx, w, h);
    glViewport(0, 0, w, h);
    return ctx;
}

static FILE *open_out(const char *outdir, const char *name, const char *ext, const char *mode)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s%s", outdir, name, ext);
    FILE *f = fopen(path, mode);
    if (!f) {
        fprintf(stderr, "cannot open %s\n", path);
        exit(1);
    }
    return f;
}

void finish_and_write(const char *outdir, const char *name)
{
    glFinish();
    const conf_image *im = &conf_cur;
    int bpp = im->format == OSMESA_RGB ? 3 : 4;
    int has_alpha = bpp == 4;
    size_t n = (size_t)im->width * im->height;
    unsigned char *rgba = malloc(n * 4);
    if (!rgba) exit(1);
    for (int y = 0; y < im->height; y++) {
        /* output row y counts from the top */
        int mem_row = im->y_up ? im->height - 1 - y : y;
        const unsigned char *src = (const unsigned char *)im->buf + (size_t)mem_row * im->row_length * bpp;
        unsigned char *dst = rgba + (size_t)y * im->width * 4;
        for (int x = 0; x < im->width; x++, src += bpp, dst += 4) {
            if (im->format == OSMESA_BGRA) {
                dst[0] = src[2]; dst[1] = src[1]; dst[2] = src[0]; dst[3] = src[3];
            } else if (im->format == OSMESA_RGB) {
                dst[0] = src[0]; dst[1] = src[1]; dst[2] = src[2]; dst[3] = 255;
            } else {
                dst[0] = src[0]; dst[1] = src[1]; dst[2] = src[2]; dst[3] = src[3];
            }
        }
    }
    FILE *f = open_out(outdir, name, ".ppm", "wb");
    fprintf(f, "P6\n%d %d\n255\n", im->width, im->height);
    for (size_t i = 0; i < n; i++)
        fwrite(rgba + i * 4, 1, 3, f);
    fclose(f);
    if (has_alpha) {
        f = open_out(outdir, name, ".pam", "wb");
        fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n",
                im->width, im->height);
        fwrite(rgba, 4, n, f);
        fclose(f);
    }
    free(rgba);

    /* Every image also records the GL error state at that point: both sides must agree. */
    FILE *e = open_out(outdir, "errors", ".txt", "a");
    fprintf(e, "%s: pending errors =", name);
    int any = 0;
    for (int guard = 0; guard < 16; guard++) {
        GLenum err = glGetError();
        if (err == GL_NO_ERROR) break;
        fprintf(e, " %s", conf_error_name(err));
        any = 1;
    }
    if (!any) fprintf(e, " GL_NO_ERROR");
    fprintf(e, "\n");
    fclose(e);
}

/* ---------------- reports ---------------- */

void report_open(const char *name)
{
    report_close();
    report_fp = open_out(conf_outdir, name, ".txt", "w");
}

void report_close(void)
{
    if (report_fp) fclose(report_fp);
    report_fp = NULL;
}

static FILE *rfp(void)
{
    if (!report_fp) report_open("report");
    return report_fp;
}

void report(const char *key, const char *fmt, ...)
{
    FILE *f = rfp();
    fprintf(f, "%s = ", key);
    va_list ap;
    va_start(ap, fmt);
    vfprintf(f, fmt, ap);
    va_end(ap);
    fprintf(f, "\n");
    fflush(f);
}

void report_f(const char *key, const GLfloat *v, int n)
{
    FILE *f = rfp();
    fprintf(f, "%s =", key);
    for (int i = 0; i < n; i++) fprintf(f, " %.6g", (double)v[i]);
    fprintf(f, "\n");
}

void report_d(const char *key, const GLdouble *v, int n)
{
    FILE *f = rfp();
    fprintf(f, "%s =", key);
    for (int i = 0; i < n; i++) fprintf(f, " %.6g", v[i]);
    fprintf(f, "\n");
}

void report_i(const char *key, const GLint *v, int n)
{
    FILE *f = rfp();
    fprintf(f, "%s =", key);
    for (int i = 0; i < n; i++) fprintf(f, " %d", v[i]);
    fprintf(f, "\n");
}

void report_b(const char *key, const GLboolean *v, int n)
{
    FILE *f = rfp();
    fprintf(f, "%s =", key);
    for (int i = 0; i < n; i++) fprintf(f, " %s", v[i] ? "TRUE" : "FALSE");
    fprintf(f, "\n");
}

const char *conf_error_name(GLenum e)
{
    static char buf[32];
    switch (e) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: snprintf(buf, sizeof buf, "0x%04x", e); return buf;
    }
}

void report_error(const char *key)
{
    report(key, "%s", conf_error_name(glGetError()));
}

void report_errors_drain(const char *key)
{
    char line[512] = "";
    for (int guard = 0; guard < 16; guard++) {
        GLenum e = glGetError();
        if (e == GL_NO_ERROR) break;
        if (line[0]) strncat(line, " ", sizeof line - strlen(line) - 1);
        strncat(line, conf_error_name(e), sizeof line - strlen(line) - 1);
    }
    report(key, "%s", line[0] ? line : "GL_NO_ERROR");
}

void conf_check_errors(const char *where)
{
    for (int guard = 0; guard < 16; guard++) {
        GLenum e = glGetError();
        if (e == GL_NO_ERROR) break;
        fprintf(stderr, "unexpected GL error at %s: %s\n", where, conf_error_name(e));
    }
}

/* ---------------- geometry ---------------- */

void conf_grid_quads(float x0, float y0, float x1, float y1, float z, int n)
{
    glNormal3f(0.0f, 0.0f, 1.0f);
    glBegin(GL_QUADS);
    for (int j = 0; j < n; j++) {
        float ya = y0 + (y1 - y0) * j / n, yb = y0 + (y1 - y0) * (j + 1) / n;
        for (int i = 0; i < n; i++) {
            float xa = x0 + (x1 - x0) * i / n, xb = x0 + (x1 - x0) * (i + 1) / n;
            glVertex3f(xa, ya, z);
            glVertex3f(xb, ya, z);
            glVertex3f(xb, yb, z);
            glVertex3f(xa, yb, z);
        }
    }
    glEnd();
}

void conf_tile(int c, int r, int cols, int rows)
{
    int tw = conf_cur.width / cols, th = conf_cur.height / rows;
    glViewport(c * tw, conf_cur.height - (r + 1) * th, tw, th);
}

void conf_strip_sphere(float r, int slices, int stacks)
{
    for (int j = 0; j < stacks; j++) {
        float t0 = 3.14159265f * j / stacks, t1 = 3.14159265f * (j + 1) / stacks;
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; i++) {
            float p = 2.0f * 3.14159265f * i / slices;
            float x0 = sinf(t0) * cosf(p), y0 = sinf(t0) * sinf(p), z0 = cosf(t0);
            float x1 = sinf(t1) * cosf(p), y1 = sinf(t1) * sinf(p), z1 = cosf(t1);
            glNormal3f(x0, y0, z0);
            glVertex3f(r * x0, r * y0, r * z0);
            glNormal3f(x1, y1, z1);
            glVertex3f(r * x1, r * y1, r * z1);
        }
        glEnd();
    }
}

void conf_sphere(double r, int slices, int stacks)
{
    GLUquadric *q = gluNewQuadric();
    gluQuadricDrawStyle(q, GLU_FILL);
    gluQuadricNormals(q, GLU_SMOOTH);
    gluSphere(q, r, slices, stacks);
    gluDeleteQuadric(q);
}

float conf_uniform(unsigned *state, float lo, float hi)
{
    unsigned x = *state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    *state = x;
    return lo + (hi - lo) * (float)(x >> 8) / 16777216.0f;
}

/* One FNV-1a step per byte of v, low byte first. */
static void fnv_word(unsigned *h, unsigned v)
{
    for (int k = 0; k < 4; k++) *h = (*h ^ ((v >> (8 * k)) & 0xff)) * 16777619u;
}

void conf_report_depths(const char *key, int w, int h)
{
    GLuint *depth = malloc(sizeof(GLuint) * (size_t)w * (size_t)h);
    glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depth);
    unsigned hd = 2166136261u, n = 0;
    for (int i = 0; i < w * h; i++) {
        if (depth[i] == 0xffffffffu) continue;
        n++;
        fnv_word(&hd, depth[i] >> 8);
        hd = (hd ^ (unsigned)i) * 16777619u;
    }
    report(key, "%u pixels h%08x", n, hd);
    free(depth);
}

void conf_report_covered(const char *key, int w, int h)
{
    GLuint *depth = malloc(sizeof(GLuint) * (size_t)w * (size_t)h);
    GLubyte *color = malloc(4 * (size_t)w * (size_t)h);
    glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depth);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, color);
    unsigned hd = 2166136261u, hc = 2166136261u, n = 0;
    for (int i = 0; i < w * h; i++) {
        if (depth[i] == 0xffffffffu) continue;
        n++;
        fnv_word(&hd, depth[i] >> 8);
        fnv_word(&hd, (unsigned)i);
        fnv_word(&hc, (unsigned)color[4 * i] | (unsigned)color[4 * i + 1] << 8 | (unsigned)color[4 * i + 2] << 16 |
                          (unsigned)color[4 * i + 3] << 24);
    }
    report(key, "%u pixels depth h%08x colour h%08x", n, hd, hc);
    free(depth);
    free(color);
}

void conf_grid_tile(int index, int cols, int size, const GLfloat clear[4])
{
    int x = (index % cols) * size, y = conf_cur.height - (index / cols + 1) * size;
    glViewport(x, y, size, size);
    glScissor(x, y, size, size);
    glEnable(GL_SCISSOR_TEST);
    glClearColor(clear[0], clear[1], clear[2], clear[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, size, 0, size, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

void conf_report_grid_tile(int index, int cols, int size)
{
    char key[32];
    snprintf(key, sizeof key, "tile %d", index);
    conf_report_rgba_hash(key, (index % cols) * size, conf_cur.height - (index / cols + 1) * size, size, size);
}

void conf_report_rgba_hash(const char *key, int x, int y, int w, int h)
{
    GLubyte *px = malloc((size_t)w * h * 4);
    if (!px) { fprintf(stderr, "out of memory\n"); exit(1); }
    glReadPixels(x, y, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px);
    unsigned hash = 2166136261u;
    for (int i = 0; i < w * h * 4; i++) hash = (hash ^ px[i]) * 16777619u;
    free(px);
    report(key, "%08x", hash);
}
