/* bench/scenes/bench.h — the timing harness shared by every benchmark scene.
 *
 * A scene program is run as:   <prog> FRAMES OUTDIR [MODE]
 * It creates an OSMesa RGBA context (24-bit depth) of the scene's size, calls scene_init() once,
 * renders one warm-up frame, then FRAMES timed frames. Each frame is timed with
 * clock_gettime(CLOCK_MONOTONIC) around scene_frame() + glFinish(). The last frame is written as
 * OUTDIR/<name>.ppm (P6, top row first). On stdout it prints exactly one line:
 *
 *   BENCH name=<name> size=<w>x<h> frames=<n> median_ms=<x> min_ms=<x> max_ms=<x> rss_kb=<VmHWM>
 *
 * and GL_RENDERER on stderr ("GL_RENDERER = ..."). Only GL 1.x core, GLU and the OSMesa API are used.
 */
#ifndef BENCH_H
#define BENCH_H

#include <stddef.h>

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>

/* Provided by each scene. */
typedef struct {
    const char *name;  /* output name (may depend on the mode) */
    int width, height;
} bench_scene;

/* Called before the context exists: pick the name and size from the mode (argv[3] or NULL). */
bench_scene scene_describe(const char *mode);
/* Called once with the context current and the viewport set: state, geometry, lists. */
void scene_init(const char *mode);
/* Draw one whole frame (including glClear). The harness calls glFinish() after it. */
void scene_frame(void);

/* ---- helpers for scenes ---- */
void bench_light4(GLenum light, GLenum pname, float a, float b, float c, float d);
void bench_material4(GLenum face, GLenum pname, float a, float b, float c, float d);
/* The mid-size scenes' view and lights (800x600): gluPerspective(40, 4/3, 1, 50), an identity
 * modelview, LIGHT0 directional (0.3, 0.6, 1) diffuse 0.7, LIGHT1 positional (-3, 2, -6) diffuse
 * (0.5, 0.4, 0.3), specular 0.6, linear attenuation 0.1; lighting, both lights and the depth test
 * enabled, clear colour 0.1 grey. */
void bench_mid_view_and_lights(void);

/* A UV sphere as an indexed triangle mesh (the same topology as a lat-long gluSphere). */
typedef struct {
    float *pos;        /* 3 floats per vertex */
    float *nrm;        /* 3 floats per vertex, unit length */
    unsigned *idx;     /* 3 indices per triangle, CCW seen from outside */
    int nverts, ntris;
} bench_mesh;
bench_mesh bench_sphere_mesh(float r, int slices, int stacks);
/* Emit the mesh with glBegin(GL_TRIANGLES)/glNormal3fv/glVertex3fv/glEnd. */
void bench_mesh_immediate(const bench_mesh *m);
/* Emit the mesh with glDrawElements(GL_TRIANGLES, GL_UNSIGNED_INT) over client arrays
 * (GL_VERTEX_ARRAY and GL_NORMAL_ARRAY must be enabled by the caller). */
void bench_mesh_elements(const bench_mesh *m);

#endif
