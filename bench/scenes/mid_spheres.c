/* mid_spheres.c — the same mid-size geometry through three submission paths, chosen by MODE:
 *   immediate  glBegin(GL_TRIANGLES) / glNormal3fv / glVertex3fv / glEnd, every frame
 *   arrays     glDrawElements(GL_TRIANGLES, GL_UNSIGNED_INT) from client vertex + normal arrays
 *   lists      glCallList of a display list compiled once from the immediate-mode calls
 * 16 spheres (4 x 4) of 40 slices x 20 stacks (1,600 triangles each, 25,600 in all), two lights
 * (directional + positional with attenuation), 800x600. The three modes draw identical images.
 * Three more modes time what headless programs add to the immediate one:
 *   colors     a glColor3fv per vertex (a colour from the normal) tracked by
 *              glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE)
 *   readback   glReadPixels(GL_RGBA, GL_UNSIGNED_BYTE) of the whole frame after drawing it
 *   readback_rgb  the same with glReadPixels(GL_RGB, GL_UNSIGNED_BYTE) and GL_PACK_ALIGNMENT 1, as
 *              programs that write PPM files read their frames */
#include "bench.h"

#include <stdlib.h>
#include <string.h>

static bench_mesh mesh;
static GLuint list;
static enum { IMMEDIATE, ARRAYS, LISTS, COLORS, READBACK, READBACK_RGB } path;
static float *colors;
static unsigned char *pixels;

bench_scene scene_describe(const char *mode)
{
    bench_scene s = {NULL, 800, 600};
    if (mode && strcmp(mode, "immediate") == 0) s.name = "mid_immediate";
    if (mode && strcmp(mode, "arrays") == 0) s.name = "mid_arrays";
    if (mode && strcmp(mode, "lists") == 0) s.name = "mid_lists";
    if (mode && strcmp(mode, "colors") == 0) s.name = "mid_colors";
    if (mode && strcmp(mode, "readback") == 0) s.name = "mid_readback";
    if (mode && strcmp(mode, "readback_rgb") == 0) s.name = "mid_readback_rgb";
    return s;
}

void scene_init(const char *mode)
{
    path = strcmp(mode, "immediate") == 0 ? IMMEDIATE
         : strcmp(mode, "arrays") == 0    ? ARRAYS
         : strcmp(mode, "colors") == 0    ? COLORS
         : strcmp(mode, "readback") == 0  ? READBACK
         : strcmp(mode, "readback_rgb") == 0 ? READBACK_RGB
                                          : LISTS;
    mesh = bench_sphere_mesh(0.9f, 40, 20);
    if (path == COLORS) {
        colors = malloc(sizeof(float) * 3 * mesh.nverts);
        for (int v = 0; v < 3 * mesh.nverts; v++) colors[v] = 0.5f + 0.5f * mesh.nrm[v];
        glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
        glEnable(GL_COLOR_MATERIAL);
    }
    if (path == READBACK || path == READBACK_RGB) pixels = malloc(800 * 600 * 4);
    if (path == READBACK_RGB) glPixelStorei(GL_PACK_ALIGNMENT, 1);
    bench_mid_view_and_lights();
    if (path == ARRAYS) {
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_NORMAL_ARRAY);
    }
    if (path == LISTS) {
        list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        bench_mesh_immediate(&mesh);
        glEndList();
    }
}

void scene_frame(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int k = 0; k < 16; k++) {
        int i = k % 4, j = k / 4;
        bench_material4(GL_FRONT, GL_DIFFUSE, 0.3f + 0.15f * i, 0.3f + 0.15f * j, 0.8f - 0.1f * i, 1);
        bench_material4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
        glMaterialf(GL_FRONT, GL_SHININESS, 10.0f + 5.0f * k);
        glPushMatrix();
        glTranslatef(-3.3f + 2.2f * i, -2.4f + 1.6f * j, -10.0f);
        glRotatef(90.0f, 1, 0, 0);
        switch (path) {
        case IMMEDIATE: case READBACK: case READBACK_RGB: bench_mesh_immediate(&mesh); break;
        case COLORS:
            glBegin(GL_TRIANGLES);
            for (int v = 0; v < 3 * mesh.ntris; v++) {
                unsigned i = mesh.idx[v];
                glColor3fv(colors + 3 * i);
                glNormal3fv(mesh.nrm + 3 * i);
                glVertex3fv(mesh.pos + 3 * i);
            }
            glEnd();
            break;
        case ARRAYS: bench_mesh_elements(&mesh); break;
        case LISTS: glCallList(list); break;
        }
        glPopMatrix();
    }
    if (path == READBACK) glReadPixels(0, 0, 800, 600, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    if (path == READBACK_RGB) glReadPixels(0, 0, 800, 600, GL_RGB, GL_UNSIGNED_BYTE, pixels);
}
