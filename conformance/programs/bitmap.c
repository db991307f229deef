/* bitmap.c — the current raster position (§2.13: glRasterPos, glWindowPos) and glBitmap (§3.7):
 * state queries, validity, lit raster colours, the pixel unpack modes, display lists, and the
 * pixels bitmaps set, into an RGBA8 buffer with a 24-bit depth buffer.
 *
 * Image bitmap (512x256, 8x4 tiles of 64x64, each cleared to (0.1, 0.1, 0.2, 0) first, pixel
 * ortho per tile). Tiles: 0 a text line of 9-pixel glyphs (glutBitmapCharacter's calls); 1 raster
 * positions at quarter pixels and fractional origins (the floor with Mesa's 1e-4); 2 unpack
 * alignments 1, 2, 8; 3 LSB_FIRST, ROW_LENGTH, SKIP_PIXELS, SKIP_ROWS; 4 invalid positions (outside
 * the volume, behind a clip plane); 5 depth test against a quad (LESS, EQUAL at the same z, GREATER);
 * 6 blending with the raster alpha; 7 lit raster colours (directional LIGHT0, default material, then
 * COLOR_MATERIAL);
 * 8 lit, positional light and spot under a rotated modelview; 9 lit, separate specular with colour
 * sum; 10 a display list holding its bitmap as compiled; 11 glWindowPos; 12 alpha test and scissor;
 * 13 a perspective projection; 14 bitmaps across the framebuffer's left and bottom edges (at the
 * tile in the image's corner); 15 glPushAttrib(CURRENT_BIT); 16 fog. Report: the raster state after each
 * step, errors, and an FNV-1a hash of each tile's RGBA bytes (exact). */
#define GL_GLEXT_PROTOTYPES
#include "../common.h"

#define W 512
#define H 256
#define TILE 64

static int tile_index;

static const GLfloat clear_color[4] = {0.1f, 0.1f, 0.2f, 0};

static void next_tile(void) { conf_grid_tile(tile_index, 8, TILE, clear_color); }

static void report_tile(void) { conf_report_grid_tile(tile_index++, 8, TILE); }

static void report_raster(const char *prefix)
{
    char key[96];
    GLfloat v[4];
    GLboolean valid;
    glGetFloatv(GL_CURRENT_RASTER_POSITION, v);
    snprintf(key, sizeof key, "%s RASTER_POSITION", prefix); report_f(key, v, 4);
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    snprintf(key, sizeof key, "%s RASTER_POSITION_VALID", prefix); report_b(key, &valid, 1);
    glGetFloatv(GL_CURRENT_RASTER_COLOR, v);
    snprintf(key, sizeof key, "%s RASTER_COLOR", prefix); report_f(key, v, 4);
    glGetFloatv(GL_CURRENT_RASTER_SECONDARY_COLOR, v);
    snprintf(key, sizeof key, "%s RASTER_SECONDARY_COLOR", prefix); report_f(key, v, 4);
    glGetFloatv(GL_CURRENT_RASTER_DISTANCE, v);
    snprintf(key, sizeof key, "%s RASTER_DISTANCE", prefix); report_f(key, v, 1);
    glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, v);
    snprintf(key, sizeof key, "%s RASTER_TEXTURE_COORDS", prefix); report_f(key, v, 4);
}

/* A 9x13 glyph (2 bytes a row, unpack alignment 1), rows bottom first: a different pattern per
 * character code, every column and row reached. */
static void glyph(int code, GLubyte out[26])
{
    for (int j = 0; j < 13; j++) {
        unsigned v = (unsigned)(code * 2654435761u) >> (j % 7);
        out[2 * j] = (GLubyte)(v ^ (0x81u << (j % 3)) ^ (j * 29u));
        out[2 * j + 1] = (GLubyte)((v >> 9) & 0x80);
    }
}

/* glutBitmapCharacter's calls: pixel store set for the font, the glyph, the advance. */
static void text(const char *s)
{
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (; *s; s++) {
        GLubyte g[26];
        glyph(*s, g);
        glBitmap(9, 13, -0.5f, 2.0f, 9.0f, 0.0f, g);
    }
    glPopClientAttrib();
}

/* A 16x16 image with a 4-byte-aligned row (its own layout for the unpack tests). */
static GLubyte pattern[64 * 40];

int main(int argc, char **argv)
{
    conf_begin(argc, argv, W, H);
    report_open("bitmap");
    for (unsigned i = 0; i < sizeof pattern; i++) pattern[i] = (GLubyte)((i * 73u + 19u) ^ (i >> 3) * 5u);

    /* ---- state ---- */
    report_raster("initial");
    glRasterPos2i(3, 4);
    report_raster("RasterPos2i(3, 4) under the identity");
    glColor4f(0.2f, 1.5f, -0.25f, 0.6f);
    glSecondaryColor3f(0.3f, 0.4f, 0.5f);
    glTexCoord4f(0.1f, 0.2f, 0.3f, 0.4f);
    glRasterPos3f(0.25f, -0.5f, 0.75f);
    report_raster("RasterPos3f, unclamped colours");
    glRasterPos4f(0.5f, 0.5f, 0.5f, 2.0f);
    report_raster("RasterPos4f w = 2");
    glRasterPos2f(1.5f, 0);
    report_raster("RasterPos2f outside");
    glBitmap(0, 0, 0, 0, 5, 5, NULL);
    report_raster("Bitmap from an invalid position");
    glWindowPos2f(10.5f, 20.25f);
    report_raster("WindowPos2f");
    glDepthRange(0.2, 0.6);
    glWindowPos3f(1, 2, 0.5f);
    report_raster("WindowPos3f z 0.5, depth range 0.2-0.6");
    glWindowPos3f(1, 2, 2.0f);
    report_raster("WindowPos3f z 2");
    glDepthRange(0, 1);
    glBitmap(0, 0, 0, 0, 3.5f, -1.25f, NULL);
    report_raster("Bitmap move only");
    glBitmap(-1, 4, 0, 0, 1, 1, pattern);
    report_error("Bitmap width -1");
    glBitmap(4, -1, 0, 0, 1, 1, pattern);
    report_error("Bitmap height -1");
    {
        GLuint bad = glGenLists(1);
        glNewList(bad, GL_COMPILE);
        glBitmap(-2, 3, 0, 0, 1, 1, pattern);
        glEndList();
        report_error("Bitmap width -2 compiled");
        glCallList(bad);
        report_error("Bitmap width -2 called from the list");
    }
    glBegin(GL_POINTS);
    glRasterPos2i(1, 1);
    glEnd();
    report_error("RasterPos inside Begin/End");
    glBegin(GL_POINTS);
    glBitmap(1, 1, 0, 0, 0, 0, pattern);
    glEnd();
    report_error("Bitmap inside Begin/End");
    report_raster("after the errors");
    glColor4f(1, 1, 1, 1);
    glSecondaryColor3f(0, 0, 0);
    glTexCoord4f(0, 0, 0, 1);

    /* ---- images ---- */
    /* 0: a line of text. */
    next_tile();
    glColor3f(0.9f, 0.8f, 0.1f);
    glRasterPos2i(2, 40);
    text("Hello");
    report_raster("tile 0 after the text");
    glColor3f(0.2f, 0.9f, 0.9f);
    glRasterPos2f(2.5f, 20.75f);
    text("g@!7q");
    report_tile();

    /* 1: quarter-pixel positions and fractional origins. */
    next_tile();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int k = 0; k < 16; k++) {
        glColor3f(0.3f + 0.04f * k, 0.9f - 0.05f * k, 0.5f);
        glRasterPos2f(2 + 15 * (k % 4) + 0.25f * k, 2 + 15 * (k / 4) + 0.25f * (k % 5));
        float xo = (k % 3) * 0.5f - 0.75f + (k == 5 ? 0.0001f : 0), yo = (k % 4) * 0.3333f - 0.5f;
        glBitmap(11, 9, xo, yo, 0, 0, pattern + 20 * k);
    }
    /* exactly on an integer after the epsilon, and just below */
    glColor3f(1, 0.2f, 0.2f);
    glRasterPos2f(30.99995f, 31.9999f);
    glBitmap(5, 5, 0, 0, 0, 0, pattern);
    report_tile();

    /* 2: unpack alignments. */
    next_tile();
    const int aligns[4] = {1, 2, 4, 8};
    for (int a = 0; a < 4; a++) {
        glPixelStorei(GL_UNPACK_ALIGNMENT, aligns[a]);
        glColor3f(0.25f * (a + 1), 0.5f, 1.0f - 0.2f * a);
        glRasterPos2i(2 + 15 * a, 4);
        glBitmap(13, 27, 0, 0, 0, 0, pattern);
        glRasterPos2i(2 + 15 * a, 34);
        glBitmap(3, 25, 0, 0, 0, 0, pattern + 7);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    report_tile();

    /* 3: LSB first, row length, skips. */
    next_tile();
    glColor3f(0.8f, 0.4f, 1.0f);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glRasterPos2i(2, 2);
    glBitmap(20, 20, 0, 0, 0, 0, pattern);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 37);
    glRasterPos2i(32, 2);
    glBitmap(20, 20, 0, 0, 0, 0, pattern);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 5);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 3);
    glRasterPos2i(2, 32);
    glBitmap(23, 25, 0, 0, 0, 0, pattern);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glRasterPos2i(32, 32);
    glBitmap(27, 29, 0, 0, 0, 0, pattern);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    report_tile();

    /* 4: invalid positions draw nothing and do not move. */
    next_tile();
    glColor3f(1, 1, 1);
    glRasterPos3f(10, 10, 1.5f); /* beyond the far plane */
    glBitmap(16, 16, 0, 0, 20, 0, pattern);
    report_raster("tile 4 past the far plane");
    glRasterPos2i(70, 10); /* right of the volume */
    glBitmap(16, 16, 0, 0, 20, 0, pattern);
    {
        GLdouble plane[4] = {1, 0, 0, -32};
        glClipPlane(GL_CLIP_PLANE0, plane);
        glEnable(GL_CLIP_PLANE0);
        glRasterPos2i(20, 40);
        report_raster("tile 4 behind a clip plane");
        glBitmap(16, 16, 0, 0, 0, 0, pattern);
        glRasterPos2i(40, 40);
        report_raster("tile 4 in front of the clip plane");
        glBitmap(16, 16, 0, 0, 0, 0, pattern);
        glDisable(GL_CLIP_PLANE0);
    }
    glRasterPos2i(4, 4);
    glBitmap(16, 16, 0, 0, 0, 0, pattern + 32);
    report_tile();

    /* 5: depth test against a quad at window z 0.5 (object z 0). */
    next_tile();
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.3f, 0.3f, 0.8f);
    glRectf(0, 0, 64, 64);
    const GLenum funcs[4] = {GL_LESS, GL_EQUAL, GL_GREATER, GL_LEQUAL};
    const float zs[4] = {0.1f, 0.0f, 0.3f, 0.0f};
    for (int f = 0; f < 4; f++) {
        glDepthFunc(funcs[f]);
        glColor3f(1, 0.8f - 0.2f * f, 0.2f * f);
        glRasterPos3f(2 + 15 * f, 8, zs[f]);
        glBitmap(13, 40, 0, 0, 0, 0, pattern + 100);
        glRasterPos3f(2 + 15 * f, 50, -zs[f]);
        glBitmap(13, 12, 0, 0, 0, 0, pattern + 300);
    }
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);
    report_tile();

    /* 6: blending with the raster alpha. */
    next_tile();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (int k = 0; k < 4; k++) {
        glColor4f(1, 0.5f, 0.1f * k, 0.2f + 0.25f * k);
        glRasterPos2i(4 + 10 * k, 4 + 10 * k);
        glBitmap(24, 24, 0, 0, 0, 0, pattern + 64 * k);
    }
    glDisable(GL_BLEND);
    report_tile();

    /* 7: lit raster colours, directional LIGHT0, default material. */
    next_tile();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    {
        GLfloat dir[4] = {1, 2, 3, 0};
        glLightfv(GL_LIGHT0, GL_POSITION, dir);
        GLfloat spec[4] = {1, 1, 1, 1};
        glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
        glMaterialf(GL_FRONT, GL_SHININESS, 17);
    }
    for (int k = 0; k < 4; k++) {
        glNormal3f(0.3f * k - 0.4f, 0.5f, 0.8f - 0.1f * k);
        glRasterPos2i(4 + 15 * k, 8);
        char key[64];
        snprintf(key, sizeof key, "tile 7 lit %d", k);
        report_raster(key);
        glBitmap(12, 48, 0, 0, 0, 0, pattern + 128);
    }
    /* under rotations (Mesa lights in object space then, as LIGHT0 is directional): the
     * colours in hexadecimal, exact */
    for (int k = 0; k < 12; k++) {
        glPushMatrix();
        glRotatef(11.0f * k + 3, 0.2f, 1, 0.4f);
        glNormal3f(0.07f * k - 0.4f, 0.45f, 0.7f);
        glRasterPos3f(0.1f, 0.2f, 0.3f);
        GLfloat v[4];
        glGetFloatv(GL_CURRENT_RASTER_COLOR, v);
        char key[64];
        snprintf(key, sizeof key, "tile 7 rotated %d RASTER_COLOR", k);
        report(key, "%a %a %a %a", v[0], v[1], v[2], v[3]);
        glPopMatrix();
    }
    /* with COLOR_MATERIAL (ambient and diffuse from the current colour) */
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.9f, 0.3f, 0.1f);
    glNormal3f(0.1f, 0.2f, 0.9f);
    glRasterPos2i(2, 60);
    report_raster("tile 7 color material");
    glBitmap(60, 3, 0, 0, 0, 0, pattern + 160);
    glColor3f(0.2f, 0.7f, 0.4f);
    glRasterPos2i(2, 57);
    report_raster("tile 7 color material, new colour");
    glBitmap(60, 2, 0, 0, 0, 0, pattern + 180);
    glDisable(GL_COLOR_MATERIAL);
    {
        GLfloat amb[4] = {0.2f, 0.2f, 0.2f, 1}, dif[4] = {0.8f, 0.8f, 0.8f, 1};
        glMaterialfv(GL_FRONT, GL_AMBIENT, amb);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
    }
    report_tile();

    /* 8: a positional spotlight, the modelview rotated and translated. */
    next_tile();
    {
        GLfloat pos[4] = {20, 30, 25, 1};
        glLightfv(GL_LIGHT0, GL_POSITION, pos);
        GLfloat sdir[3] = {-0.2f, -0.4f, -1};
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, sdir);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 50);
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 3);
        glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.01f);
        GLfloat amb[4] = {0.1f, 0.2f, 0.05f, 1};
        glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
    }
    glTranslatef(32, 32, 0);
    glRotatef(25, 0.3f, 0.2f, 1);
    glTranslatef(-32, -32, 0);
    for (int k = 0; k < 4; k++) {
        glNormal3f(0.1f * k, 0.2f, 0.9f);
        glRasterPos3f(6 + 14 * k, 10 + 8 * k, 0.2f * k - 0.3f);
        char key[64];
        snprintf(key, sizeof key, "tile 8 spot %d", k);
        report_raster(key);
        glBitmap(12, 20, 0, 0, 0, 0, pattern + 200);
    }
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0);
    glLoadIdentity();
    report_tile();

    /* 9: separate specular, the secondary colour summed. */
    next_tile();
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    for (int k = 0; k < 4; k++) {
        glNormal3f(0.2f, 0.3f * k - 0.3f, 1);
        glRasterPos3f(4 + 15 * k, 8, 0.5f);
        char key[64];
        snprintf(key, sizeof key, "tile 9 separate %d", k);
        report_raster(key);
        glBitmap(12, 48, 0, 0, 0, 0, pattern + 400);
    }
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glDisable(GL_LIGHTING);
    report_tile();

    /* 10: a display list keeps the image it was compiled with. */
    next_tile();
    GLubyte image[8 * 24];
    for (int i = 0; i < (int)sizeof image; i++) image[i] = (GLubyte)(i * 37);
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glColor3f(0.9f, 0.3f, 0.6f);
    glRasterPos2i(6, 6);
    glBitmap(40, 24, 0, 0, 5, 30, image);
    glBitmap(40, 24, 0, 0, 0, 0, image);
    glEndList();
    report_raster("tile 10 compiled, not run");
    memset(image, 0xff, sizeof image);
    glCallList(list);
    report_raster("tile 10 after the list");
    report_tile();

    /* 11: glWindowPos in the tile's window coordinates, colours clamped. */
    next_tile();
    glColor4f(1.5f, 0.25f, -1, 1);
    glWindowPos2i(3 * TILE + 5, H - 2 * TILE + 6);
    glBitmap(20, 20, 0, 0, 22, 0, pattern + 500);
    glColor4f(0.4f, 0.9f, 0.4f, 1);
    glWindowPos3f(3 * TILE + 30.5f, H - 2 * TILE + 35.75f, 0.25f);
    glBitmap(20, 20, 0.25f, 0.5f, 0, 0, pattern + 600);
    report_tile();

    /* 12: alpha test and scissor. */
    next_tile();
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glColor4f(1, 1, 0, 0.4f);
    glRasterPos2i(4, 4);
    glBitmap(24, 24, 0, 0, 0, 0, pattern);
    glColor4f(0, 1, 1, 0.6f);
    glRasterPos2i(34, 4);
    glBitmap(24, 24, 0, 0, 0, 0, pattern);
    glDisable(GL_ALPHA_TEST);
    glEnable(GL_SCISSOR_TEST);
    glScissor(4 * TILE + 10, H - 2 * TILE + 36, 30, 10);
    glColor3f(1, 0.5f, 0.5f);
    glRasterPos2i(4, 34);
    glBitmap(56, 26, 0, 0, 0, 0, pattern);
    glDisable(GL_SCISSOR_TEST);
    report_tile();

    /* 13: a perspective projection: window z and distance from the eye. */
    next_tile();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50, 1, 0.5, 20);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    for (int k = 0; k < 4; k++) {
        glColor3f(0.2f + 0.2f * k, 1 - 0.2f * k, 0.4f);
        glRasterPos3f(-1.2f + 0.7f * k, -1.0f + 0.5f * k, -2.0f - 1.5f * k);
        char key[64];
        snprintf(key, sizeof key, "tile 13 perspective %d", k);
        report_raster(key);
        glBitmap(14, 14, 0, 0, 0, 0, pattern + 700);
    }
    glDisable(GL_DEPTH_TEST);
    report_tile();

    /* 14: across the framebuffer's edges (the bottom left tile), the position inside. */
    tile_index = 24;
    next_tile();
    glColor3f(0.6f, 1, 0.3f);
    glRasterPos2i(2, 2);
    glBitmap(30, 30, 10, 12, 0, 0, pattern + 800);
    glRasterPos2f(40.5f, 3.5f);
    glBitmap(20, 20, 0.5f, 8.75f, 0, 0, pattern + 900);
    report_tile();

    /* 15: glPushAttrib(CURRENT_BIT) saves the raster position. */
    next_tile();
    glColor3f(0.5f, 0.6f, 0.7f);
    glRasterPos2i(10, 10);
    glPushAttrib(GL_CURRENT_BIT);
    glColor3f(1, 0, 0);
    glRasterPos2i(40, 40);
    glBitmap(10, 10, 0, 0, 0, 0, pattern);
    glPopAttrib();
    report_raster("tile 15 popped");
    glBitmap(10, 10, 0, 0, 0, 0, pattern);
    report_tile();

    /* 16: fog (GL_LINEAR over the eye distance) under a perspective projection. */
    next_tile();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50, 1, 0.5, 20);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 1);
    glFogf(GL_FOG_END, 8);
    {
        GLfloat fog_color[4] = {0.9f, 0.9f, 0.9f, 1};
        glFogfv(GL_FOG_COLOR, fog_color);
    }
    for (int k = 0; k < 4; k++) {
        glColor3f(0.1f, 0.2f + 0.2f * k, 0.9f);
        glRasterPos3f(-1.2f + 0.7f * k, -1.0f + 0.5f * k, -2.0f - 1.5f * k);
        glBitmap(14, 14, 0, 0, 0, 0, pattern + 1000);
    }
    /* a range behind the eye: the factor at distance 0 is -1/3, clamped to 0 (all fog colour) */
    glFogf(GL_FOG_START, -4);
    glFogf(GL_FOG_END, -1);
    glWindowPos2i(2 * TILE + 4, 2);
    glBitmap(20, 10, 0, 0, 0, 0, pattern + 1100);
    glDisable(GL_FOG);
    report_tile();

    conf_check_errors("end");
    report_errors_drain("errors at the end");
    report_close();
    finish_and_write(conf_outdir, "bitmap");
    return 0;
}
