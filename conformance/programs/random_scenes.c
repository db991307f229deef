/* random_scenes.c — lit scenes whose state is drawn at random (a fixed xorshift sequence, so
 * every run draws the same ones): up to 8 lights of every kind placed under random modelviews,
 * random light-model and material settings (front and back), COLOR_MATERIAL modes, NORMALIZE /
 * RESCALE_NORMAL, smooth or flat shading, culling and front face, depth functions, blending and
 * polygon modes, over spheres, GLU cylinders and disks, and immediate-mode, vertex-array and
 * display-list primitives of every type with random positions, colours and normals (some zero,
 * some not unit).
 *
 * It covers combinations the other programs do not set up one by one, and found differences
 * from Mesa that are now fixed (a NaN lit colour, a quad's left-over vertex, the fused window
 * transform behind depth ties; see the git log). It avoids what differs on purpose or does not
 * repeat on Mesa:
 *   - COLOR_MATERIAL(GL_BACK) with two-sided lighting (quirk_colormat_back);
 *   - a specular term beside a zero shininess (quirk_zero_shininess_spot);
 *   - a display list holding one incomplete quad (quirk_dlist_short_quads);
 *   - gluSphere (its south-pole normal is partly uninitialised in libGLU 9.0.2);
 * Left in: Mesa draws some scenes of other seeds differently from run to run, or depending on
 * how many vertices went before (its vertex buffer's wrap); none of those is among these 48.
 *
 * Each scene is its own image (scene_NN.ppm/.pam). RANDOM_SCENES (default 48) and RANDOM_SEED
 * (default 1) can be set at build time to explore more (`gcc -DRANDOM_SCENES=500 ...`), and
 * -DEXTRA_STATE adds random viewports, depth ranges, scissor boxes, colour masks and line widths;
 * with -DTRACE, -DTRACE_DEPTH also prints every written depth value (24 bits). */
#include "../common.h"

#ifndef RANDOM_SCENES
#define RANDOM_SCENES 48
#endif
#ifndef RANDOM_SEED
#define RANDOM_SEED 1u
#endif

#define W 96
#define H 96

/* Exploring a difference: -DTRACE prints each scene's choices to stderr, -DONLY_OBJECT=mask
 * draws only the objects j whose bit is set in it, -DFIRST_SCENE=k draws nothing before scene k
 * (what is not drawn still consumes its random numbers), -DONLY_LIGHT=i (below). */
#ifdef TRACE
#define trace(...) fprintf(stderr, __VA_ARGS__)
#else
#define trace(...) ((void)0)
#endif
static int object_index;
#ifndef FIRST_SCENE
#define FIRST_SCENE 0
#endif
#ifndef ONLY_OBJECT
#define ONLY_OBJECT (~0)
#endif
static int scene_index;
#define DRAWN (scene_index >= FIRST_SCENE && ((ONLY_OBJECT >> object_index) & 1))

static unsigned rng_state;

static unsigned next_u32(void)
{
    unsigned x = rng_state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    rng_state = x;
    return x;
}

/* Uniform in [lo, hi), from 24 random bits (exact in float). */
static float uniform(float lo, float hi)
{
    return lo + (hi - lo) * (float)(next_u32() >> 8) / 16777216.0f;
}

static int below(int n) { return (int)(next_u32() % (unsigned)n); }
static int chance(int percent) { return below(100) < percent; }

/* A colour component: mostly in [0, 1], sometimes above 1 or negative. */
static float component(void)
{
    int k = below(20);
    if (k == 0) return uniform(-0.5f, 0.0f);
    if (k == 1) return uniform(1.0f, 2.0f);
    return uniform(0.0f, 1.0f);
}

static void random_color(GLfloat c[4])
{
    for (int i = 0; i < 3; i++) c[i] = component();
    c[3] = chance(80) ? 1.0f : uniform(0.0f, 1.0f);
}

static void random_unit(GLfloat v[3])
{
    float x, y, z, l;
    do {
        x = uniform(-1, 1);
        y = uniform(-1, 1);
        z = uniform(-1, 1);
        l = x * x + y * y + z * z;
    } while (l < 0.01f || l > 1.0f);
    l = sqrtf(l);
    v[0] = x / l;
    v[1] = y / l;
    v[2] = z / l;
}

static void random_rotation(void)
{
    GLfloat a[3];
    random_unit(a);
    glRotatef(uniform(-180, 180), a[0], a[1], a[2]);
}

static void random_light(GLenum light)
{
    GLfloat c[4], p[4], d[3];
    glEnable(light);
    random_color(c);
    glLightfv(light, GL_AMBIENT, c);
    trace("  light %d ambient %g %g %g %g\n", (int)(light - GL_LIGHT0), c[0], c[1], c[2], c[3]);
    random_color(c);
    glLightfv(light, GL_DIFFUSE, c);
    trace("    diffuse %g %g %g %g\n", c[0], c[1], c[2], c[3]);
    random_color(c);
    glLightfv(light, GL_SPECULAR, c);
    trace("    specular %g %g %g %g\n", c[0], c[1], c[2], c[3]);
    /* Placed under a modelview of its own: identity (eye space), or a rotation and translation. */
    glPushMatrix();
    if (chance(50)) {
        glLoadIdentity();
    } else {
        random_rotation();
        float x = uniform(-2, 2), y = uniform(-2, 2), z = uniform(-2, 2);
        glTranslatef(x, y, z);
    }
    int kind = below(4);
    if (kind == 0) { /* directional */
        random_unit(p);
        p[3] = 0.0f;
    } else {
        p[0] = uniform(-4, 4);
        p[1] = uniform(-4, 4);
        p[2] = uniform(-4, 6);
        p[3] = chance(85) ? 1.0f : uniform(0.5f, 2.0f);
    }
    glLightfv(light, GL_POSITION, p);
    trace("  light %d kind %d pos %g %g %g %g\n", (int)(light - GL_LIGHT0), kind, p[0], p[1], p[2], p[3]);
#ifdef TRACE
    {
        GLfloat e[4];
        glGetLightfv(light, GL_POSITION, e);
        trace("    eye position %.9g %.9g %.9g %.9g\n", e[0], e[1], e[2], e[3]);
    }
#endif
    if (kind >= 2 || chance(10)) { /* spot (a directional spot too, sometimes) */
        random_unit(d);
        if (chance(30)) { d[0] *= 3.0f; d[1] *= 3.0f; d[2] *= 3.0f; }
        glLightfv(light, GL_SPOT_DIRECTION, d);
        float cutoff = chance(15) ? 90.0f : uniform(5, 90);
        float exponent = chance(30) ? 0.0f : uniform(0, 128);
        glLightf(light, GL_SPOT_CUTOFF, cutoff);
        glLightf(light, GL_SPOT_EXPONENT, exponent);
        trace("    spot direction %g %g %g cutoff %g exponent %g\n", d[0], d[1], d[2], cutoff, exponent);
#ifdef TRACE
        {
            GLfloat e[4];
            glGetLightfv(light, GL_SPOT_DIRECTION, e);
            trace("    eye spot direction %.9g %.9g %.9g\n", e[0], e[1], e[2]);
        }
#endif
    }
    glPopMatrix();
    if (kind != 0 && chance(60)) {
        float k0 = uniform(0.2f, 2.0f);
        float k1 = chance(50) ? uniform(0, 0.5f) : 0.0f;
        float k2 = chance(50) ? uniform(0, 0.2f) : 0.0f;
        glLightf(light, GL_CONSTANT_ATTENUATION, k0);
        glLightf(light, GL_LINEAR_ATTENUATION, k1);
        glLightf(light, GL_QUADRATIC_ATTENUATION, k2);
        trace("    attenuation %g %g %g\n", k0, k1, k2);
    }
}

/* Some material of the scene has a zero shininess (see random_material). */
static int zero_shininess;

static void random_material(GLenum face)
{
    GLfloat c[4];
    random_color(c);
    glMaterialfv(face, GL_AMBIENT, c);
    trace("  material 0x%x ambient %g %g %g %g\n", face, c[0], c[1], c[2], c[3]);
    random_color(c);
    glMaterialfv(face, GL_DIFFUSE, c);
    trace("    diffuse %g %g %g %g\n", c[0], c[1], c[2], c[3]);
    random_color(c);
    glMaterialfv(face, GL_SPECULAR, c);
    trace("    specular %g %g %g %g\n", c[0], c[1], c[2], c[3]);
    if (chance(30)) {
        random_color(c);
        glMaterialfv(face, GL_EMISSION, c);
        trace("    emission %g %g %g %g\n", c[0], c[1], c[2], c[3]);
    } else {
        GLfloat zero[4] = {0, 0, 0, 1};
        glMaterialfv(face, GL_EMISSION, zero);
    }
    float shininess = chance(10) ? 0.0f : uniform(0, 128);
    glMaterialf(face, GL_SHININESS, shininess);
    trace("  material 0x%x shininess %g\n", face, shininess);
    if (shininess == 0.0f) {
        /* No specular term beside a zero shininess: for spot and attenuated lights Mesa takes
         * (n·VP)^(n·VP) where GL has (n·h)^0 = 1 (quirk_zero_shininess_spot). */
        static const GLfloat black[4] = {0, 0, 0, 1};
        glMaterialfv(face, GL_SPECULAR, black);
        zero_shininess = 1;
    }
}

/* Per-vertex attributes of the immediate-mode and array primitives. */
#define MAXV 24
static GLfloat vpos[MAXV][3], vnrm[MAXV][3], vcol[MAXV][4];

static void random_vertices(int n)
{
    for (int i = 0; i < n; i++) {
        for (int k = 0; k < 3; k++) vpos[i][k] = uniform(-1.2f, 1.2f);
        int nk = below(10);
        if (nk == 0) {
            vnrm[i][0] = vnrm[i][1] = vnrm[i][2] = 0.0f; /* zero normal */
        } else {
            random_unit(vnrm[i]);
            if (nk == 1) { vnrm[i][0] *= 2.5f; vnrm[i][1] *= 2.5f; vnrm[i][2] *= 2.5f; }
        }
        random_color(vcol[i]);
        trace("    v%d pos %g %g %g normal %g %g %g color %g %g %g %g\n", i, vpos[i][0], vpos[i][1], vpos[i][2],
              vnrm[i][0], vnrm[i][1], vnrm[i][2], vcol[i][0], vcol[i][1], vcol[i][2], vcol[i][3]);
    }
}

static const GLenum modes[] = {GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES,
                               GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};

static void immediate(GLenum mode, int n, int colors)
{
    glBegin(mode);
    for (int i = 0; i < n; i++) {
        if (colors) glColor4fv(vcol[i]);
        glNormal3fv(vnrm[i]);
        glVertex3fv(vpos[i]);
    }
    glEnd();
}

static void arrays(GLenum mode, int n, int colors)
{
    int elements = chance(50);
    GLushort idx[MAXV];
    if (elements) {
        for (int i = 0; i < n; i++) idx[i] = (GLushort)(chance(80) ? i : below(n));
        trace("    elements");
        for (int i = 0; i < n; i++) trace(" %d", idx[i]);
        trace("\n");
    }
    if (!DRAWN) return;
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, vpos);
    glNormalPointer(GL_FLOAT, 0, vnrm);
    if (colors) {
        glEnableClientState(GL_COLOR_ARRAY);
        glColorPointer(4, GL_FLOAT, 0, vcol);
    }
    if (elements)
        glDrawElements(mode, n, GL_UNSIGNED_SHORT, idx);
    else
        glDrawArrays(mode, 0, n);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
}

#ifdef TRACE
/* The lighting state as GL reports it, before an object is drawn. */
static void dump_state(void)
{
    GLfloat v[16];
    for (int i = 0; i < 8; i++) {
        GLenum l = GL_LIGHT0 + (GLenum)i;
        trace("    L%d enabled %d", i, glIsEnabled(l));
        glGetLightfv(l, GL_AMBIENT, v); trace(" a %.9g %.9g %.9g %.9g", v[0], v[1], v[2], v[3]);
        glGetLightfv(l, GL_DIFFUSE, v); trace(" d %.9g %.9g %.9g %.9g", v[0], v[1], v[2], v[3]);
        glGetLightfv(l, GL_SPECULAR, v); trace(" s %.9g %.9g %.9g %.9g", v[0], v[1], v[2], v[3]);
        glGetLightfv(l, GL_POSITION, v); trace(" p %.9g %.9g %.9g %.9g", v[0], v[1], v[2], v[3]);
        glGetLightfv(l, GL_SPOT_DIRECTION, v); trace(" sd %.9g %.9g %.9g", v[0], v[1], v[2]);
        glGetLightfv(l, GL_SPOT_EXPONENT, v); trace(" se %.9g", v[0]);
        glGetLightfv(l, GL_SPOT_CUTOFF, v); trace(" sc %.9g", v[0]);
        glGetLightfv(l, GL_CONSTANT_ATTENUATION, v); trace(" k %.9g", v[0]);
        glGetLightfv(l, GL_LINEAR_ATTENUATION, v); trace(" %.9g", v[0]);
        glGetLightfv(l, GL_QUADRATIC_ATTENUATION, v); trace(" %.9g\n", v[0]);
    }
    for (int f = 0; f < 2; f++) {
        GLenum face = f ? GL_BACK : GL_FRONT;
        trace("    M%d", f);
        glGetMaterialfv(face, GL_AMBIENT, v); trace(" a %.9g %.9g %.9g %.9g", v[0], v[1], v[2], v[3]);
        glGetMaterialfv(face, GL_DIFFUSE, v); trace(" d %.9g %.9g %.9g %.9g", v[0], v[1], v[2], v[3]);
        glGetMaterialfv(face, GL_SPECULAR, v); trace(" s %.9g %.9g %.9g %.9g", v[0], v[1], v[2], v[3]);
        glGetMaterialfv(face, GL_EMISSION, v); trace(" e %.9g %.9g %.9g %.9g", v[0], v[1], v[2], v[3]);
        glGetMaterialfv(face, GL_SHININESS, v); trace(" sh %.9g\n", v[0]);
    }
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, v);
    trace("    LM a %.9g %.9g %.9g %.9g", v[0], v[1], v[2], v[3]);
    GLint i[4];
    glGetIntegerv(GL_LIGHT_MODEL_LOCAL_VIEWER, i); trace(" local %d", i[0]);
    glGetIntegerv(GL_LIGHT_MODEL_TWO_SIDE, i); trace(" two %d", i[0]);
    glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, i); trace(" cc 0x%x", i[0]);
    trace(" normalize %d rescale %d cm %d depth %d cull %d blend %d\n", glIsEnabled(GL_NORMALIZE), glIsEnabled(GL_RESCALE_NORMAL),
          glIsEnabled(GL_COLOR_MATERIAL), glIsEnabled(GL_DEPTH_TEST), glIsEnabled(GL_CULL_FACE), glIsEnabled(GL_BLEND));
    GLdouble cd;
    glGetDoublev(GL_DEPTH_CLEAR_VALUE, &cd);
    glGetFloatv(GL_PROJECTION_MATRIX, v);
    trace("    clear depth %.9g projection", cd);
    for (int k = 0; k < 16; k++) trace(" %.9g", v[k]);
    trace("\n");
}
#endif

static void random_object(GLUquadric *q, int colors)
{
    glPushMatrix();
    float x = uniform(-0.8f, 0.8f), y = uniform(-0.8f, 0.8f), z = uniform(-0.8f, 0.8f);
    glTranslatef(x, y, z);
    random_rotation();
    if (chance(20)) {
        float sx = uniform(0.4f, 1.6f), sy = uniform(0.4f, 1.6f), sz = uniform(0.4f, 1.6f);
        glScalef(sx, sy, sz);
    }
    if (colors) {
        GLfloat c[4];
        random_color(c);
        glColor4fv(c);
    }
    int kind = below(6);
    trace("  object %d kind %d\n", object_index, kind);
#ifdef TRACE
    {
        GLfloat m[16], c[4];
        glGetFloatv(GL_MODELVIEW_MATRIX, m);
        glGetFloatv(GL_CURRENT_COLOR, c);
        trace("    modelview");
        for (int i = 0; i < 16; i++) trace(" %.9g", m[i]);
        trace("\n    color %.9g %.9g %.9g %.9g\n", c[0], c[1], c[2], c[3]);
        dump_state();
    }
#endif
    if (kind == 0) {
        float r = uniform(0.3f, 1.0f);
        int sl = 8 + below(24), st = 6 + below(18);
        trace("    sphere %.9g %d %d\n", r, sl, st);
        if (DRAWN) conf_strip_sphere(r, sl, st);
    } else if (kind == 1) {
        float r0 = uniform(0, 0.6f), r1 = uniform(0, 0.6f), h = uniform(0.3f, 1.5f);
        int sl = 6 + below(20), st = 1 + below(4);
        if (DRAWN) gluCylinder(q, r0, r1, h, sl, st);
    } else if (kind == 2) {
        float r0 = uniform(0, 0.3f), r1 = uniform(0.4f, 1.0f);
        int sl = 6 + below(20), lo = 1 + below(3);
        if (DRAWN) gluDisk(q, r0, r1, sl, lo);
    } else {
        GLenum mode = modes[below(10)];
        int n = 3 + below(MAXV - 3);
        random_vertices(n);
        int path = below(3);
        trace("    mode %d, %d vertices, path %d\n", (int)mode, n, path);
        if (path == 1) {
            arrays(mode, n, colors);
        } else if (!DRAWN) {
        } else if (path == 0) {
            immediate(mode, n, colors);
        } else {
            /* A display list holding one incomplete quad (3 vertices of QUADS or QUAD_STRIP):
             * Mesa draws it as a triangle (quirk_dlist_short_quads); drawn as one here. */
            if (n == 3 && (mode == GL_QUADS || mode == GL_QUAD_STRIP)) mode = GL_TRIANGLES;
            GLuint list = glGenLists(1);
            glNewList(list, GL_COMPILE);
            immediate(mode, n, colors);
            glEndList();
            glCallList(list);
            glDeleteLists(list, 1);
        }
    }
    glPopMatrix();
}

static const GLenum depth_funcs[] = {GL_LESS, GL_LEQUAL, GL_GREATER, GL_ALWAYS, GL_NOTEQUAL, GL_GEQUAL};
static const GLenum cm_modes[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE};
static const GLenum cm_faces[] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
static const GLenum blend_src[] = {GL_SRC_ALPHA, GL_ONE, GL_DST_COLOR, GL_ONE_MINUS_DST_ALPHA};
static const GLenum blend_dst[] = {GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO, GL_SRC_COLOR};

/* Every state a scene sets, back to its initial value (explicitly: Mesa's glPopAttrib does not
 * restore every light, see quirk_pop_enable_lights). */
static void reset_state(void)
{
    static const GLfloat black[4] = {0, 0, 0, 1}, white[4] = {1, 1, 1, 1}, amb[4] = {0.2f, 0.2f, 0.2f, 1},
                         dif[4] = {0.8f, 0.8f, 0.8f, 1}, pos[4] = {0, 0, 1, 0}, dir[3] = {0, 0, -1};
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int i = 0; i < 8; i++) {
        GLenum l = GL_LIGHT0 + (GLenum)i;
        glDisable(l);
        glLightfv(l, GL_AMBIENT, black);
        glLightfv(l, GL_DIFFUSE, i == 0 ? white : black);
        glLightfv(l, GL_SPECULAR, i == 0 ? white : black);
        glLightfv(l, GL_POSITION, pos);
        glLightfv(l, GL_SPOT_DIRECTION, dir);
        glLightf(l, GL_SPOT_EXPONENT, 0);
        glLightf(l, GL_SPOT_CUTOFF, 180);
        glLightf(l, GL_CONSTANT_ATTENUATION, 1);
        glLightf(l, GL_LINEAR_ATTENUATION, 0);
        glLightf(l, GL_QUADRATIC_ATTENUATION, 0);
    }
    glDisable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, amb);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, black);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, black);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0);
    glColor4f(1, 1, 1, 1);
    glNormal3f(0, 0, 1);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glDisable(GL_NORMALIZE);
    glDisable(GL_RESCALE_NORMAL);
    glShadeModel(GL_SMOOTH);
    glDisable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ZERO);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPointSize(1);
#ifdef EXTRA_STATE
    glViewport(0, 0, W, H);
    glDepthRange(0, 1);
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glLineWidth(1);
#endif
}

static void scene(int k)
{
    trace("scene %d\n", k);
    scene_index = k;
    reset_state();
    zero_shininess = 0;
    GLfloat bg[4];
    random_color(bg);
    glClearColor(bg[0], bg[1], bg[2], 1.0f);
    glClearDepth(chance(80) ? 1.0 : (double)uniform(0.5f, 1.0f));
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (chance(70)) {
        float fovy = uniform(30, 70), near = uniform(0.5f, 2.0f), far = uniform(8, 20);
        gluPerspective(fovy, 1.0, near, far);
        trace("  perspective %g %g %g\n", fovy, near, far);
    } else {
        float near = uniform(-1, 2), far = uniform(6, 12);
        glOrtho(-2, 2, -2, 2, near, far);
        trace("  ortho %g %g\n", near, far);
    }
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -4.5f);
    random_rotation();

    glEnable(GL_LIGHTING);
    int lights = 1 + below(8);
    GLenum chosen[8];
    for (int i = 0; i < lights; i++) {
        chosen[i] = GL_LIGHT0 + (GLenum)below(8);
        random_light(chosen[i]);
    }
#ifdef ONLY_LIGHT
    /* Exploring: only the light set up by call ONLY_LIGHT stays on. */
    for (int i = 0; i < lights; i++) glDisable(chosen[i]);
    if (ONLY_LIGHT < lights) glEnable(chosen[ONLY_LIGHT]);
#endif
    GLfloat lma[4];
    random_color(lma);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lma);
    trace("  light model ambient %.9g %.9g %.9g %.9g\n", lma[0], lma[1], lma[2], lma[3]);
    int local = chance(50), two = chance(40), separate = chance(30);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, local);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, two);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, separate ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
    trace("  local viewer %d two-side %d separate specular %d\n", local, two, separate);

    if (chance(70)) {
        random_material(GL_FRONT_AND_BACK);
    } else {
        random_material(GL_FRONT);
        random_material(GL_BACK);
    }
    int colors = chance(50);
    if (colors && chance(70)) {
        int face = below(3), mode = below(5);
        /* Not GL_BACK with two-sided lighting: Mesa computes only the red channel of that light
         * product (quirk_colormat_back, a documented difference). */
        if (two && cm_faces[face] == GL_BACK) face = 2;
        /* Nor a specular colour beside a zero shininess (see random_material). */
        if (zero_shininess && cm_modes[mode] == GL_SPECULAR) mode = 1;
        glColorMaterial(cm_faces[face], cm_modes[mode]);
        glEnable(GL_COLOR_MATERIAL);
        trace("  color material %d %d\n", face, mode);
    }
    int n = below(3);
    if (n == 1) glEnable(GL_NORMALIZE);
    if (n == 2) glEnable(GL_RESCALE_NORMAL);
    int smooth = chance(75);
    glShadeModel(smooth ? GL_SMOOTH : GL_FLAT);
    trace("  colors %d normalize/rescale %d smooth %d\n", colors, n, smooth);
    if (chance(30)) {
        int back = chance(70);
        glEnable(GL_CULL_FACE);
        glCullFace(back ? GL_BACK : GL_FRONT);
        trace("  cull %s\n", back ? "back" : "front");
    }
    if (chance(30)) {
        glFrontFace(GL_CW);
        trace("  front face CW\n");
    }
    if (chance(85)) {
        GLenum func = chance(60) ? GL_LESS : depth_funcs[below(6)];
        int mask = chance(10);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(func);
        if (mask) glDepthMask(GL_FALSE);
        trace("  depth test 0x%x mask off %d\n", func, mask);
    }
    if (chance(20)) {
        glEnable(GL_BLEND);
        int src = below(4), dst = below(4);
        glBlendFunc(blend_src[src], blend_dst[dst]);
        trace("  blend %d %d\n", src, dst);
    }
    if (chance(10)) {
        GLenum pm = chance(50) ? GL_LINE : GL_POINT;
        glPolygonMode(GL_FRONT_AND_BACK, pm);
        trace("  polygon mode 0x%x\n", pm);
    }
    if (chance(15)) {
        float size = uniform(1, 4);
        glPointSize(size);
        trace("  point size %g\n", size);
    }

#ifdef EXTRA_STATE
    /* Exploring more state (not in the default scenes): viewport, depth range, scissor,
     * colour mask, line width and point size. */
    if (chance(40)) {
        int x = below(40) - 10, y = below(40) - 10, w = 40 + below(70), h = 40 + below(70);
        glViewport(x, y, w, h);
        trace("  viewport %d %d %d %d\n", x, y, w, h);
    }
    if (chance(30)) {
        float n = uniform(0, 0.5f), f = uniform(0.5f, 1);
        glDepthRange(n, f);
        trace("  depth range %g %g\n", n, f);
    }
    if (chance(25)) {
        int x = below(60), y = below(60), w = below(60), h = below(60);
        glEnable(GL_SCISSOR_TEST);
        glScissor(x, y, w, h);
        trace("  scissor %d %d %d %d\n", x, y, w, h);
    }
    if (chance(15)) {
        int r = chance(50), g = chance(50), b = chance(50);
        glColorMask(r, g, b, GL_TRUE);
        trace("  color mask %d %d %d\n", r, g, b);
    }
    if (chance(20)) {
        float lw = uniform(1, 4);
        glLineWidth(lw);
        trace("  line width %g\n", lw);
    }
#endif
    GLUquadric *q = gluNewQuadric();
    gluQuadricNormals(q, chance(80) ? GLU_SMOOTH : GLU_FLAT);
    if (chance(15)) gluQuadricOrientation(q, GLU_INSIDE);
    int objects = 1 + below(5);
    for (object_index = 0; object_index < objects; object_index++) random_object(q, colors);
    gluDeleteQuadric(q);

    char name[32];
    snprintf(name, sizeof name, "scene_%02d", k);
    conf_check_errors(name);
#ifdef TRACE_DEPTH
    {
        static GLuint depth[W * H];
        glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depth);
        for (int i = 0; i < W * H; i++)
            if (depth[i] != 0xffffffffu) trace("  depth %d %d %u\n", i % W, i / W, depth[i] >> 8);
    }
#endif
    finish_and_write(conf_outdir, name);
}

int main(int argc, char **argv)
{
    OSMesaContext ctx = conf_begin(argc, argv, W, H);
    rng_state = 0x9e3779b9u * RANDOM_SEED + 12345u;
    for (int k = 0; k < RANDOM_SCENES; k++) scene(k);
    OSMesaDestroyContext(ctx);
    return 0;
}
