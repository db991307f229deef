/* bench/scenes/bench.c — see bench.h. */
#define _POSIX_C_SOURCE 200809L
#include "bench.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* Peak resident set size in kB (VmHWM), or -1. */
static long peak_rss_kb(void)
{
    FILE *f = fopen("/proc/self/status", "r");
    if (!f) return -1;
    char line[256];
    long kb = -1;
    while (fgets(line, sizeof line, f)) {
        if (strncmp(line, "VmHWM:", 6) == 0) {
            kb = strtol(line + 6, NULL, 10);
            break;
        }
    }
    fclose(f);
    return kb;
}

static void write_ppm(const char *outdir, const char *name, const unsigned char *rgba, int w, int h)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s.ppm", outdir, name);
    FILE *f = fopen(path, "wb");
    if (!f) {
        fprintf(stderr, "cannot open %s\n", path);
        exit(1);
    }
    fprintf(f, "P6\n%d %d\n255\n", w, h);
    unsigned char *row = malloc((size_t)w * 3);
    if (!row) exit(1);
    for (int y = 0; y < h; y++) {
        const unsigned char *src = rgba + (size_t)(h - 1 - y) * w * 4; /* OSMesa rows are bottom-up */
        for (int x = 0; x < w; x++) {
            row[3 * x] = src[4 * x];
            row[3 * x + 1] = src[4 * x + 1];
            row[3 * x + 2] = src[4 * x + 2];
        }
        fwrite(row, 1, (size_t)w * 3, f);
    }
    free(row);
    fclose(f);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s FRAMES OUTDIR [MODE]\n", argv[0]);
        return 2;
    }
    int frames = atoi(argv[1]);
    const char *outdir = argv[2];
    const char *mode = argc > 3 ? argv[3] : NULL;
    if (frames < 1) frames = 1;
    bench_scene sc = scene_describe(mode);
    if (!sc.name) {
        fprintf(stderr, "unknown mode %s\n", mode ? mode : "(none)");
        return 2;
    }

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx) {
        fprintf(stderr, "OSMesaCreateContextExt failed\n");
        return 1;
    }
    unsigned char *buf = calloc((size_t)sc.width * sc.height, 4);
    if (!buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, sc.width, sc.height)) {
        fprintf(stderr, "OSMesaMakeCurrent failed\n");
        return 1;
    }
    glDisable(GL_DITHER);
    const GLubyte *r = glGetString(GL_RENDERER);
    fprintf(stderr, "GL_RENDERER = %s\n", r ? (const char *)r : "(null)");
    glViewport(0, 0, sc.width, sc.height);
    scene_init(mode);

    scene_frame(); /* warm-up: JIT compilation, first-touch allocations */
    glFinish();

    double *t = malloc(sizeof(double) * frames);
    if (!t) return 1;
    for (int i = 0; i < frames; i++) {
        double t0 = now_ms();
        scene_frame();
        glFinish();
        t[i] = now_ms() - t0;
    }
    GLenum err = glGetError();
    if (err != GL_NO_ERROR) fprintf(stderr, "unexpected GL error 0x%04x\n", err);

    write_ppm(outdir, sc.name, buf, sc.width, sc.height);
    qsort(t, frames, sizeof(double), cmp_double);
    double median = frames % 2 ? t[frames / 2] : 0.5 * (t[frames / 2 - 1] + t[frames / 2]);
    printf("BENCH name=%s size=%dx%d frames=%d median_ms=%.3f min_ms=%.3f max_ms=%.3f rss_kb=%ld\n", sc.name,
           sc.width, sc.height, frames, median, t[0], t[frames - 1], peak_rss_kb());
    free(t);
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}

void bench_light4(GLenum light, GLenum pname, float a, float b, float c, float d)
{
    GLfloat v[4] = {a, b, c, d};
    glLightfv(light, pname, v);
}

void bench_material4(GLenum face, GLenum pname, float a, float b, float c, float d)
{
    GLfloat v[4] = {a, b, c, d};
    glMaterialfv(face, pname, v);
}

void bench_mid_view_and_lights(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 800.0 / 600.0, 1.0, 50.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    bench_light4(GL_LIGHT0, GL_POSITION, 0.3f, 0.6f, 1.0f, 0.0f);
    bench_light4(GL_LIGHT0, GL_DIFFUSE, 0.7f, 0.7f, 0.7f, 1);
    bench_light4(GL_LIGHT1, GL_POSITION, -3.0f, 2.0f, -6.0f, 1.0f);
    bench_light4(GL_LIGHT1, GL_DIFFUSE, 0.5f, 0.4f, 0.3f, 1);
    bench_light4(GL_LIGHT1, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.1f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.1f, 0.1f, 0.1f, 1);
}

bench_mesh bench_sphere_mesh(float r, int slices, int stacks)
{
    bench_mesh m;
    m.nverts = (slices + 1) * (stacks + 1);
    m.ntris = slices * stacks * 2;
    m.pos = malloc(sizeof(float) * 3 * m.nverts);
    m.nrm = malloc(sizeof(float) * 3 * m.nverts);
    m.idx = malloc(sizeof(unsigned) * 3 * m.ntris);
    if (!m.pos || !m.nrm || !m.idx) exit(1);
    const double pi = 3.14159265358979323846;
    for (int j = 0; j <= stacks; j++) {
        double phi = pi * j / stacks; /* 0 at +z */
        for (int i = 0; i <= slices; i++) {
            double th = 2 * pi * i / slices;
            int v = j * (slices + 1) + i;
            float nx = (float)(sin(phi) * cos(th)), ny = (float)(sin(phi) * sin(th)), nz = (float)cos(phi);
            m.nrm[3 * v] = nx;
            m.nrm[3 * v + 1] = ny;
            m.nrm[3 * v + 2] = nz;
            m.pos[3 * v] = r * nx;
            m.pos[3 * v + 1] = r * ny;
            m.pos[3 * v + 2] = r * nz;
        }
    }
    int k = 0;
    for (int j = 0; j < stacks; j++) {
        for (int i = 0; i < slices; i++) {
            unsigned a = j * (slices + 1) + i, b = a + 1, c = a + slices + 1, d = c + 1;
            /* a (phi_j, th_i), c (phi_j+1, th_i): CCW from outside is a, c, b then b, c, d */
            m.idx[k++] = a; m.idx[k++] = c; m.idx[k++] = b;
            m.idx[k++] = b; m.idx[k++] = c; m.idx[k++] = d;
        }
    }
    return m;
}

void bench_mesh_immediate(const bench_mesh *m)
{
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 3 * m->ntris; k++) {
        unsigned v = m->idx[k];
        glNormal3fv(m->nrm + 3 * v);
        glVertex3fv(m->pos + 3 * v);
    }
    glEnd();
}

void bench_mesh_elements(const bench_mesh *m)
{
    glVertexPointer(3, GL_FLOAT, 0, m->pos);
    glNormalPointer(GL_FLOAT, 0, m->nrm);
    glDrawElements(GL_TRIANGLES, 3 * m->ntris, GL_UNSIGNED_INT, m->idx);
}
