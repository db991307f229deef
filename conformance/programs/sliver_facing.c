/* sliver_facing.c — the face of slivers whose float area and snapped area disagree.
 * A sliver (three almost collinear vertices) can change its winding when its vertices snap to the
 * rasterizer's 1/256-pixel grid. Mesa llvmpipe culls a filled triangle, and picks its two-sided
 * colours, by the winding of the snapped outline (its setup); when the draw goes through Mesa's draw
 * pipeline (here: a vertex of the same draw outside the view volume), the pipeline's cull stage has
 * culled it by the float winding first. Polygons drawn as lines take the float winding throughout.
 *   probe: one sliver of a lit sphere's silhouette (random_scenes seed 25, scene 29, whose one pixel
 *     differed) in both vertex orders, filled and as lines, each with and without two-sided lighting
 *     (front colour white, back red), under no culling, GL_BACK and GL_FRONT, on both paths
 *     (48 reports; lines take the float face for their two-sided colours too);
 *   random: 160 slivers, a vertex 0.0005 to 0.004 pixel off the segment of the other two, each drawn
 *     alone with two-sided lighting under GL_BACK and under GL_FRONT culling, on both paths.
 * Each drawn alone on a cleared buffer with its covered pixels reported (count and hashes of depth
 * and colour), so one pixel of difference fails the program. Image: the random slivers together,
 * two-sided, GL_BACK. */
#include <math.h>
#include "../common.h"

#define W 96
#define H 96

static int clipped_too;

/* A vertex at window position (x, y), y measured down from the top row. */
static void vtx(float x, float y) { glVertex2f(x, (float)H - y); }

static void sliver(const float v[3][2], int reversed)
{
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 3; k++) {
        int j = reversed ? 2 - k : k;
        vtx(v[j][0], v[j][1]);
    }
    if (clipped_too) {
        /* a small triangle outside the view volume, in the same draw: Mesa's draw pipeline runs */
        glVertex2f(500, 500);
        glVertex2f(501, 500);
        glVertex2f(500, 501);
    }
    glEnd();
}

static void lighting(int two_sided)
{
    if (!two_sided) {
        glDisable(GL_LIGHTING);
        glColor3f(1, 1, 1);
        return;
    }
    GLfloat white[4] = {1, 1, 1, 1}, red[4] = {1, 0, 0, 1}, black[4] = {0, 0, 0, 1};
    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, white);
    glMaterialfv(GL_FRONT, GL_AMBIENT, white);
    glMaterialfv(GL_BACK, GL_AMBIENT, red);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, black);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, black);
    glNormal3f(0, 0, 1);
}

static void cull(int c)
{
    if (c == 0) {
        glDisable(GL_CULL_FACE);
    } else {
        glEnable(GL_CULL_FACE);
        glCullFace(c == 1 ? GL_BACK : GL_FRONT);
    }
}

static const char *cull_name[] = {"none", "back", "front"};

int main(int argc, char **argv)
{
    OSMesaContext ctx = conf_begin(argc, argv, W, H);
    report_open("sliver_facing");
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glClearColor(0, 0, 0, 1);
    char key[160];

    const float probe[3][2] = {{32.70205f, 39.5963f}, {32.61805f, 39.972076f}, {31.836903f, 43.46183f}};
    const char *modes[] = {"fill", "fill two-sided", "line", "line two-sided"};
    for (clipped_too = 0; clipped_too < 2; clipped_too++)
        for (int m = 0; m < 4; m++)
            for (int rev = 0; rev < 2; rev++)
                for (int c = 0; c < 3; c++) {
                    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
                    lighting(m == 1 || m == 3);
                    glPolygonMode(GL_FRONT_AND_BACK, m >= 2 ? GL_LINE : GL_FILL);
                    cull(c);
                    sliver(probe, rev);
                    snprintf(key, sizeof key, "probe %s %s cull %s%s", modes[m], rev ? "reversed" : "as given",
                             cull_name[c], clipped_too ? " (pipeline)" : "");
                    conf_report_covered(key, W, H);
                }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    /* Random slivers: a from..to segment of 3 to 30 pixels, the third vertex at a fraction t of it,
     * pushed 0.0005-0.004 pixel off it to either side. */
    unsigned rng = 0x51f0u;
    float sl[160][3][2];
    for (int i = 0; i < 160; i++) {
        float x0 = conf_uniform(&rng, 8, 88), y0 = conf_uniform(&rng, 8, 88);
        float len = conf_uniform(&rng, 3, 30), ang = conf_uniform(&rng, 0, 6.2831853f);
        float dx = cosf(ang) * len, dy = sinf(ang) * len;
        float t = conf_uniform(&rng, 0.1f, 0.9f), off = conf_uniform(&rng, 0.0005f, 0.004f);
        if (conf_uniform(&rng, 0, 1) < 0.5f) off = -off;
        sl[i][0][0] = x0;
        sl[i][0][1] = y0;
        sl[i][1][0] = x0 + t * dx - off * dy / len;
        sl[i][1][1] = y0 + t * dy + off * dx / len;
        sl[i][2][0] = x0 + dx;
        sl[i][2][1] = y0 + dy;
    }
    lighting(1);
    for (clipped_too = 0; clipped_too < 2; clipped_too++)
        for (int c = 1; c < 3; c++)
            for (int i = 0; i < 160; i++) {
                glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
                cull(c);
                sliver(sl[i], 0);
                snprintf(key, sizeof key, "random %d cull %s%s", i, cull_name[c], clipped_too ? " (pipeline)" : "");
                conf_report_covered(key, W, H);
            }

    clipped_too = 0;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    cull(1);
    for (int i = 0; i < 160; i++) sliver(sl[i], 0);
    conf_check_errors("sliver_facing");
    finish_and_write(conf_outdir, "sliver_facing");
    report_close();
    OSMesaDestroyContext(ctx);
    return 0;
}
