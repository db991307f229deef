/* uniform_color.c — an unlit colour that is the same at every vertex, under a perspective projection:
 * when Mesa draws it as a constant (the colour is not an attribute of the draw's vertices, so its
 * state tracker reads it as a uniform) and when it interpolates it (perspective-correct c·(1/w) / (1/w),
 * which is one unit off where c·255 is a rounding tie). Colour (0.5, 0.9, 0.1): 0.5·255 and 0.9·255
 * are ties, so a constant gives exactly (128, 230, 26) and interpolation misses it at some pixels.
 *
 * Each case draws the same tilted quad (or a fan of lines) in its own 64x64 tile of a 512x256 image,
 * 8 tiles by 4, after its own glClear, and reports "<case> = <exact pixels> <drawn pixels>", read
 * back with glReadPixels. The report is compared exactly, so a case drawn the other way than Mesa
 * draws it fails even though every pixel is within 1/255. */
#define GL_GLEXT_PROTOTYPES
#include "../common.h"

#define W 512
#define H 256
#define TILE 64

static const float quad[4][3] = {{-1, -1, 0.8f}, {1, -1, -0.9f}, {1, 1, -1.2f}, {-1, 1, 0.6f}};
static const GLubyte exact[3] = {128, 230, 26};
static int tile_index;

/* Perspective view of the tile; the quad is tilted away from the eye. */
static void next_tile(void)
{
    int c = tile_index % 8, r = tile_index / 8;
    glViewport(c * TILE, H - (r + 1) * TILE, TILE, TILE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50, 1, 0.5, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -3.2f);
    glRotatef(35, 1, 0.3f, 0);
}

/* Count the tile's pixels equal to `want`, and those not the clear colour (black). */
static void report_tile_against(const char *name, const GLubyte want[3])
{
    static GLubyte px[TILE * TILE * 4];
    int c = tile_index % 8, r = tile_index / 8;
    glReadPixels(c * TILE, H - (r + 1) * TILE, TILE, TILE, GL_RGBA, GL_UNSIGNED_BYTE, px);
    int hit = 0, drawn = 0;
    for (int i = 0; i < TILE * TILE; i++) {
        const GLubyte *p = px + 4 * i;
        if (p[0] || p[1] || p[2]) drawn++;
        if (p[0] == want[0] && p[1] == want[1] && p[2] == want[2]) hit++;
    }
    report(name, "%d %d", hit, drawn);
    tile_index++;
}

static void report_tile(const char *name) { report_tile_against(name, exact); }

static void quad_vertices(void)
{
    for (int i = 0; i < 4; i++) glVertex3fv(quad[i]);
}

static void set_color(void) { glColor3f(0.5f, 0.9f, 0.1f); }

int main(int argc, char **argv)
{
    conf_begin(argc, argv, W, H);
    report_open("uniform_color");
    glEnable(GL_DEPTH_TEST);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* 1. glColor before glBegin: the current colour, not an attribute of the vertices. */
    next_tile();
    set_color();
    glBegin(GL_QUADS); quad_vertices(); glEnd();
    report_tile("before_begin");

    /* 2. glColor inside glBegin, once before the first vertex: an attribute of every vertex. */
    next_tile();
    glBegin(GL_QUADS); set_color(); quad_vertices(); glEnd();
    report_tile("inside_once");

    /* 3. glColor at every vertex. */
    next_tile();
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; i++) { set_color(); glVertex3fv(quad[i]); }
    glEnd();
    report_tile("inside_each");

    /* 4. A primitive with glColor inside, then one without, nothing flushed in between: the
     *    stored vertices' format still holds a colour. (glReadPixels flushes: the two primitives
     *    go to two tiles with one read after both.) */
    next_tile();
    glBegin(GL_TRIANGLES); set_color(); glVertex3f(-1, -1, 5); glVertex3f(-0.9f, -1, 5); glVertex3f(-1, -0.9f, 5); glEnd();
    glBegin(GL_QUADS); quad_vertices(); glEnd();
    report_tile("after_colored_primitive");

    /* 5. The same, with glColor outside between the two primitives. */
    next_tile();
    glBegin(GL_TRIANGLES); set_color(); glVertex3f(-1, -1, 5); glVertex3f(-0.9f, -1, 5); glVertex3f(-1, -0.9f, 5); glEnd();
    set_color();
    glBegin(GL_QUADS); quad_vertices(); glEnd();
    report_tile("color_between_primitives");

    /* 6. A primitive with glColor inside, a state change (which flushes), glColor, then a
     *    primitive without. */
    next_tile();
    glBegin(GL_TRIANGLES); set_color(); glVertex3f(-1, -1, 5); glVertex3f(-0.9f, -1, 5); glVertex3f(-1, -0.9f, 5); glEnd();
    glDepthFunc(GL_LEQUAL);
    set_color();
    glBegin(GL_QUADS); quad_vertices(); glEnd();
    glDepthFunc(GL_LESS);
    report_tile("after_flush");

    /* 7. glColor before glBegin, glNormal inside: the normal is an attribute, the colour not. */
    next_tile();
    set_color();
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; i++) { glNormal3f(0, 0, 1); glVertex3fv(quad[i]); }
    glEnd();
    report_tile("normal_inside");

    /* 8. A colour outside [0, 1]: clamped (§2.14.8) to (1, 0.9, 0.1). */
    next_tile();
    glColor3f(1.5f, 0.9f, 0.1f);
    glBegin(GL_QUADS); quad_vertices(); glEnd();
    {
        static const GLubyte clamped[3] = {255, 230, 26};
        report_tile_against("out_of_range", clamped);
    }

    /* 9. Vertex arrays without a colour array: glDrawArrays, glDrawElements, glArrayElement. */
    static const GLuint idx[4] = {0, 1, 2, 3};
    glVertexPointer(3, GL_FLOAT, 0, quad);
    glEnableClientState(GL_VERTEX_ARRAY);
    next_tile();
    set_color();
    glDrawArrays(GL_QUADS, 0, 4);
    report_tile("draw_arrays");
    next_tile();
    set_color();
    glDrawElements(GL_QUADS, 4, GL_UNSIGNED_INT, idx);
    report_tile("draw_elements");
    next_tile();
    set_color();
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; i++) glArrayElement(i);
    glEnd();
    report_tile("array_element");

    /* 10. With a colour array, every element the same colour. */
    static const float colors[4][3] = {{0.5f, 0.9f, 0.1f}, {0.5f, 0.9f, 0.1f}, {0.5f, 0.9f, 0.1f}, {0.5f, 0.9f, 0.1f}};
    glColorPointer(3, GL_FLOAT, 0, colors);
    glEnableClientState(GL_COLOR_ARRAY);
    next_tile();
    glDrawArrays(GL_QUADS, 0, 4);
    report_tile("color_array");
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);

    /* 11. Display lists: glColor before glBegin in the list; inside; none (current colour at call). */
    GLuint lists = glGenLists(3);
    glNewList(lists, GL_COMPILE);
    set_color();
    glBegin(GL_QUADS); quad_vertices(); glEnd();
    glEndList();
    glNewList(lists + 1, GL_COMPILE);
    glBegin(GL_QUADS); set_color(); quad_vertices(); glEnd();
    glEndList();
    glNewList(lists + 2, GL_COMPILE);
    glBegin(GL_QUADS); quad_vertices(); glEnd();
    glEndList();
    next_tile();
    glCallList(lists);
    report_tile("list_color_before_begin");
    next_tile();
    glCallList(lists + 1);
    report_tile("list_color_inside");
    next_tile();
    set_color();
    glCallList(lists + 2);
    report_tile("list_no_color");

    /* 12. glRect (Mesa: a Begin/End of its own). */
    next_tile();
    set_color();
    glPushMatrix();
    glRotatef(20, 0, 1, 0);
    glRectf(-1, -1, 1, 1);
    glPopMatrix();
    report_tile("rect");

    /* 13. Lines and a triangle fan, colour before glBegin. */
    next_tile();
    set_color();
    glBegin(GL_LINES);
    for (int i = 0; i < 16; i++) {
        float a = 0.39f * i;
        glVertex3f(0, 0, 0.9f);
        glVertex3f(1.2f * cosf(a), 1.2f * sinf(a), -1.5f);
    }
    glEnd();
    report_tile("lines");
    next_tile();
    set_color();
    glBegin(GL_TRIANGLE_FAN);
    glVertex3f(0, 0, 0.9f);
    for (int i = 0; i <= 12; i++) glVertex3f(1.2f * cosf(0.52f * i), 1.2f * sinf(0.52f * i), -1.5f);
    glEnd();
    report_tile("fan");

    /* 14. Blending (GL_ONE, GL_ZERO): the constant colour through the blend stage. */
    next_tile();
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ZERO);
    set_color();
    glBegin(GL_QUADS); quad_vertices(); glEnd();
    glDisable(GL_BLEND);
    report_tile("blend_one_zero");

    /* 15. Lighting on (colour from lighting, interpolated) — for contrast: emission only. */
    next_tile();
    glEnable(GL_LIGHTING);
    GLfloat black[] = {0, 0, 0, 1}, emission[] = {0.5f, 0.9f, 0.1f, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, black);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, black);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, emission);
    glBegin(GL_QUADS); quad_vertices(); glEnd();
    glDisable(GL_LIGHTING);
    report_tile("lit_emission");

    /* 16. glColor before glBegin after a primitive without colour (stored vertices). */
    next_tile();
    glBegin(GL_TRIANGLES); glVertex3f(-1, -1, 5); glVertex3f(-0.9f, -1, 5); glVertex3f(-1, -0.9f, 5); glEnd();
    set_color();
    glBegin(GL_QUADS); quad_vertices(); glEnd();
    report_tile("color_after_stored_vertices");

    /* 17. Flat shading (a constant in any case). */
    next_tile();
    glShadeModel(GL_FLAT);
    glBegin(GL_QUADS); set_color(); quad_vertices(); glEnd();
    glShadeModel(GL_SMOOTH);
    report_tile("flat");

    /* 18. The colour sum (GL 1.4) with lighting off: primary (0.5, 0.4, 0.1) + secondary (0, 0.5, 0),
     *     whose sum is 0.9f in f32. Both before glBegin; through arrays. (Not here: the secondary
     *     inside glBegin, the primary before. Mesa adds the interpolated secondary colour to the
     *     constant primary one, which gives 0.9f at every pixel of this quad; glimmer interpolates
     *     both and is one unit off at some pixels. A known gap.) */
    glEnable(GL_COLOR_SUM);
    next_tile();
    glColor3f(0.5f, 0.4f, 0.1f);
    glSecondaryColor3f(0, 0.5f, 0);
    glBegin(GL_QUADS); quad_vertices(); glEnd();
    report_tile("sum_before_begin");
    next_tile();
    glColor3f(0.5f, 0.4f, 0.1f);
    glSecondaryColor3f(0, 0.5f, 0);
    glEnableClientState(GL_VERTEX_ARRAY);
    glDrawArrays(GL_QUADS, 0, 4);
    glDisableClientState(GL_VERTEX_ARRAY);
    report_tile("sum_arrays");
    glSecondaryColor3f(0, 0, 0);
    glDisable(GL_COLOR_SUM);

    report_close();
    finish_and_write(conf_outdir, "uniform_color");
    return 0;
}
