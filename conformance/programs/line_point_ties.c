/* line_point_ties.c — lines and points whose fixed-point positions fall exactly halfway between two
 * 1/256-pixel steps. llvmpipe's line and point setup round such a tie away from zero (util_iround), its
 * triangle setup to even; a tie decides whether a pixel centre lies on an edge of a line's parallelogram,
 * and which rows a point of even size covers.
 * Every vertex is given in window coordinates (rasterizer orientation: y down from the top row) through
 * identity matrices and a 256x256 viewport, so that the window coordinates are exactly the ones chosen
 * (checked: "inexact vertices" must be 0).
 * Each primitive is drawn alone on a cleared buffer and its covered pixels reported (count and a hash of
 * their positions), so one pixel of difference fails the program:
 *   points: sizes 1, 2, 2.5, 3, 4 at centres whose x and y are ties (k + 0.5)/256 past a pixel corner or
 *     past a pixel centre (the case the survey found: y = 255 + 128.5/256, a 2x2 point one row off);
 *   lines: 8 directions (x-major, y-major, both senses, slanted) with endpoints at tie fractions, pixel
 *     centres and corners, width 1;
 *   survey: two lines of a lit sphere wireframe (both senses) whose setup meets a tie in the minor
 *     coordinate after the diamond-exit shift, translated by whole pixels into this viewport;
 *   widths: lines of width 1.5, 2, 2.5, 3 (2.5 rounds to 3, away from zero);
 *   random: 240 lines (widths 1-3) and 120 points (sizes 1-4) at coordinates on a 1/512 grid, where
 *     ties are frequent.
 * Images points, lines, random: all of a section drawn together, each primitive in its own colour.
 * line_point_ties.txt: the per-primitive coverage. */
#include "../common.h"

#define S 256

static int inexact;
static unsigned rng = 2463534242u;
static unsigned next_u(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 17;
    rng ^= rng << 5;
    return rng;
}

/* A vertex at window position (xr, yr), y measured down from the top row. With the 256x256 viewport
 * the window transform is x = 128 ndc_x + 128, y = 128 - 128 ndc_y, exact for these ndc values. */
static void vtx(float xr, float yr)
{
    float nx = (xr - 128.0f) / 128.0f, ny = (128.0f - yr) / 128.0f;
    if (fmaf(nx, 128.0f, 128.0f) != xr || fmaf(ny, -128.0f, 128.0f) != yr) inexact++;
    glVertex2f(nx, ny);
}

typedef struct {
    int is_line;
    float x0, y0, x1, y1, size;
} prim;

static void color_of(int i)
{
    glColor3ub((GLubyte)(80 + (i * 37) % 176), (GLubyte)(80 + (i * 71) % 176), (GLubyte)(80 + (i * 113) % 176));
}

static void draw(const prim *p)
{
    if (p->is_line) {
        glLineWidth(p->size);
        glBegin(GL_LINES);
        vtx(p->x0, p->y0);
        vtx(p->x1, p->y1);
        glEnd();
    } else {
        glPointSize(p->size);
        glBegin(GL_POINTS);
        vtx(p->x0, p->y0);
        glEnd();
    }
}

/* Draw p alone and report the pixels it covers. */
static void coverage(const char *section, int i, const prim *p)
{
    static unsigned char px[S * S * 4];
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
    draw(p);
    glReadPixels(0, 0, S, S, GL_RGBA, GL_UNSIGNED_BYTE, px);
    unsigned h = 2166136261u, n = 0;
    for (int k = 0; k < S * S; k++) {
        if (px[4 * k] == 0) continue;
        n++;
        for (int b = 0; b < 4; b++) h = (h ^ (((unsigned)k >> (8 * b)) & 0xff)) * 16777619u;
    }
    char key[160];
    if (p->is_line)
        snprintf(key, sizeof key, "%s %d line (%a,%a)-(%a,%a) w%g", section, i, p->x0, p->y0, p->x1, p->y1, p->size);
    else
        snprintf(key, sizeof key, "%s %d point (%a,%a) s%g", section, i, p->x0, p->y0, p->size);
    report(key, "%u pixels h%08x", n, h);
}

static void section(const char *name, const prim *ps, int n, int image)
{
    for (int i = 0; i < n; i++) coverage(name, i, &ps[i]);
    if (image) {
        glClear(GL_COLOR_BUFFER_BIT);
        for (int i = 0; i < n; i++) {
            color_of(i);
            draw(&ps[i]);
        }
        finish_and_write(conf_outdir, name);
    }
}

#define MAXP 512
static prim ps[MAXP];

int main(int argc, char **argv)
{
    conf_begin(argc, argv, S, S);
    glClearColor(0, 0, 0, 1);
    report_open("line_point_ties");
    /* Fractions of a pixel: ties (k + 0.5)/256 past a corner and past a centre, centres, corners. */
    static const float tie[8] = {0.5f / 256, 127.5f / 256, 128.5f / 256, 255.5f / 256,
                                 0.5f + 0.5f / 256, 0.5f + 127.5f / 256, 0.5f - 0.5f / 256, 0.5f + 63.5f / 256};
    static const float frac[10] = {0.5f / 256, 127.5f / 256, 128.5f / 256, 255.5f / 256,
                                   0.5f + 0.5f / 256, 0.5f + 127.5f / 256, 0.5f - 0.5f / 256, 0.5f + 63.5f / 256,
                                   0.5f, 0.0f};

    /* points */
    static const float sizes[5] = {1, 2, 2.5f, 3, 4};
    int n = 0;
    for (int s = 0; s < 5; s++)
        for (int fy = 0; fy < 8; fy++)
            for (int fx = 0; fx < 4; fx++) {
                prim p = {0, 8.0f + 12 * (s * 4 + fx) + tie[(fx * 3 + fy) % 8], 8.0f + 12 * fy + tie[fy], 0, 0, sizes[s]};
                ps[n++] = p;
            }
    section("points", ps, n, 1);

    /* lines at tie fractions, 8 directions */
    static const int dir[8][2] = {{11, 0}, {-11, 0}, {0, 11}, {0, -11}, {11, 4}, {-11, -4}, {4, 11}, {-4, -11}};
    n = 0;
    for (int d = 0; d < 8; d++)
        for (int i = 0; i < 32; i++) {
            int cell = d * 32 + i, cx = cell % 16, cy = cell / 16;
            float bx = 16.0f * cx + (dir[d][0] < 0 ? 13 : 2), by = 16.0f * cy + (dir[d][1] < 0 ? 13 : 2);
            prim p = {1, bx + frac[next_u() % 10], by + frac[next_u() % 10],
                      bx + dir[d][0] + frac[next_u() % 10], by + dir[d][1] + frac[next_u() % 10], 1};
            ps[n++] = p;
        }
    section("lines", ps, n, 1);

    /* two wireframe lines of the survey (x-major, a tie in y after the diamond-exit shift), both senses */
    n = 0;
    {
        static const float sv[2][4] = {{0x1.9c50f8p+7f, 0x1.7bb7f2p+7f, 0x1.a74358p+7f, 0x1.730872p+7f},
                                       {0x1.caa2a8p+7f, 0x1.8f89p+7f, 0x1.dbb138p+7f, 0x1.81b9f4p+7f}};
        for (int i = 0; i < 2; i++) {
            prim a = {1, sv[i][0], sv[i][1], sv[i][2], sv[i][3], 1};
            prim b = {1, sv[i][2], sv[i][3], sv[i][0], sv[i][1], 1};
            ps[n++] = a;
            ps[n++] = b;
        }
    }
    section("survey", ps, n, 0);

    /* wide lines */
    n = 0;
    {
        static const float widths[4] = {1.5f, 2, 2.5f, 3};
        for (int w = 0; w < 4; w++)
            for (int d = 0; d < 8; d++) {
                float bx = 40.0f + 50 * w, by = 20.0f + 28 * d + tie[(w + d) % 8];
                prim p = {1, bx + tie[d], by, bx + 30 + tie[(d + 3) % 8], by + (float)(d % 3) * 4 - 4, widths[w]};
                ps[n++] = p;
            }
    }
    section("widths", ps, n, 0);

    /* random lines and points on a 1/512 grid */
    n = 0;
    for (int i = 0; i < 240; i++) {
        float x0 = 8.0f + (float)(next_u() % (240 * 512)) / 512.0f, y0 = 8.0f + (float)(next_u() % (240 * 512)) / 512.0f;
        float dx = (float)((int)(next_u() % (60 * 512)) - 30 * 512) / 512.0f;
        float dy = (float)((int)(next_u() % (60 * 512)) - 30 * 512) / 512.0f;
        float x1 = fminf(fmaxf(x0 + dx, 4.0f), 252.0f), y1 = fminf(fmaxf(y0 + dy, 4.0f), 252.0f);
        static const float widths[6] = {1, 1, 1, 2, 2.5f, 3};
        prim p = {1, x0, y0, x1, y1, widths[next_u() % 6]};
        ps[n++] = p;
    }
    for (int i = 0; i < 120; i++) {
        static const float psz[5] = {1, 2, 2, 3, 4};
        prim p = {0, 8.0f + (float)(next_u() % (240 * 512)) / 512.0f, 8.0f + (float)(next_u() % (240 * 512)) / 512.0f,
                  0, 0, psz[next_u() % 5]};
        ps[n++] = p;
    }
    section("random", ps, n, 1);

    report("inexact vertices", "%d", inexact);
    conf_check_errors("line_point_ties");
    return 0;
}
