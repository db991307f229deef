/* mid_spheres.c — the same mid-size geometry through three submission paths, chosen by MODE:
 *   immediate  glBegin(GL_TRIANGLES) / glNormal3fv / glVertex3fv / glEnd, every frame
 *   arrays     glDrawElements(GL_TRIANGLES, GL_UNSIGNED_INT) from client vertex + normal arrays
 *   lists      glCallList of a display list compiled once from the immediate-mode calls
 * 16 spheres (4 x 4) of 40 slices x 20 stacks (1,600 triangles each, 25,600 in all), two lights
 * (directional + positional with attenuation), 800x600. The three modes draw identical images. */
#include "bench.h"

#include <string.h>

static bench_mesh mesh;
static GLuint list;
static enum { IMMEDIATE, ARRAYS, LISTS } path;

bench_scene scene_describe(const char *mode)
{
    bench_scene s = {NULL, 800, 600};
    if (mode && strcmp(mode, "immediate") == 0) s.name = "mid_immediate";
    if (mode && strcmp(mode, "arrays") == 0) s.name = "mid_arrays";
    if (mode && strcmp(mode, "lists") == 0) s.name = "mid_lists";
    return s;
}

void scene_init(const char *mode)
{
    path = strcmp(mode, "immediate") == 0 ? IMMEDIATE : strcmp(mode, "arrays") == 0 ? ARRAYS : LISTS;
    mesh = bench_sphere_mesh(0.9f, 40, 20);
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
        case IMMEDIATE: bench_mesh_immediate(&mesh); break;
        case ARRAYS: bench_mesh_elements(&mesh); break;
        case LISTS: glCallList(list); break;
        }
        glPopMatrix();
    }
}
