/* osmesa_api.c — the OSMesa API itself.
 * - OSMesaGetIntegerv WIDTH/HEIGHT/FORMAT/TYPE/ROW_LENGTH/Y_UP/MAX_WIDTH>0/MAX_HEIGHT>0 after MakeCurrent (ctx A,
 *   RGBA, 96x64 buffer) -> osmesa_api.txt.
 * - OSMesaGetColorBuffer (width, height, format, buffer pointer == our buffer) and OSMesaGetDepthBuffer
 *   (width, height, bytesPerValue, the raw value at a cleared pixel, and the values at a cleared pixel and under a
 *   quad at window depth 0.5 normalised by 2^GL_DEPTH_BITS-1 (low bits), 5 decimals). Mesa: 24-bit depth comes back
 *   as 4 bytes per value with the depth in the low 24 bits (cleared = 16777215).
 * - OSMesaGetCurrentContext() == A.
 * - OSMesaPixelStore(OSMESA_Y_UP, 0): rows are then stored top-down; image rgba_yup0 is drawn with an asymmetric
 *   pattern (red bar at the bottom of the GL window, i.e. in the LAST memory rows) and saved by reading memory
 *   top-down, so it must look the same as rgba_yup1 (the same scene with Y_UP 1).
 * - OSMesaPixelStore(OSMESA_ROW_LENGTH, 128) on a 96-wide view of a 128x64 buffer: pixels land with a 128 stride
 *   (image rowlength, saved with row_length 128, width 96; the bytes to the right are checked untouched).
 * - format OSMESA_BGRA (image bgra) on its own context. (OSMESA_RGB: see quirk_osmesa_rgb.c.)
 * - depth 16 and 32 bits: contexts created with 16 and 32 depth bits, GL_DEPTH_BITS reported, a depth-tested
 *   scene drawn (images depth16, depth32); the 32-bit request's reported bits are whatever Mesa grants.
 * - two contexts in one process rendering different things into different buffers, switched back and forth
 *   (images two_ctx_a, two_ctx_b), state isolation checked (glIsEnabled(LIGHTING) per context).
 * - OSMesaGetProcAddress("glLightfv") and ("OSMesaGetIntegerv") non-NULL, glLightfv callable through it
 *   (unknown names: see quirk_proc_address.c). */
#include "../common.h"

static void scene(float r, float g, float b)
{
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1, 0, 0);
    glRectf(-1, -1, 1, -0.7f);              /* red bar at the bottom */
    glBegin(GL_TRIANGLES);
    glColor3f(r, g, b); glVertex2f(-0.8f, -0.5f);
    glColor3f(g, b, r); glVertex2f(0.9f, -0.2f);
    glColor3f(b, r, g); glVertex2f(-0.3f, 0.9f);
    glEnd();
}

static void depth_scene(void)
{
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50, 1.5, 0.5, 50);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* two nearly coplanar intersecting quads far away: depth precision shows */
    glBegin(GL_QUADS);
    glColor3f(1, 0.5f, 0); glVertex3f(-8, -5, -30); glVertex3f(8, -5, -30); glVertex3f(8, 5, -31); glVertex3f(-8, 5, -31);
    glColor3f(0, 0.5f, 1); glVertex3f(-8, -5, -31); glVertex3f(8, -5, -31); glVertex3f(8, 5, -30); glVertex3f(-8, 5, -30);
    glEnd();
    glDisable(GL_DEPTH_TEST);
}

int main(int argc, char **argv)
{
    conf_init(argc, argv);
    report_open("osmesa_api");
    const int W = 96, H = 64;

    OSMesaContext A = conf_create_context();
    unsigned char *bufA = conf_make_current(A, W, H);
    glViewport(0, 0, W, H);
    report("OSMesaGetCurrentContext == A", "%d", OSMesaGetCurrentContext() == A);
    static const struct { GLint e; const char *n; } q[] = {
        {OSMESA_WIDTH, "OSMESA_WIDTH"}, {OSMESA_HEIGHT, "OSMESA_HEIGHT"}, {OSMESA_FORMAT, "OSMESA_FORMAT"},
        {OSMESA_TYPE, "OSMESA_TYPE"}, {OSMESA_ROW_LENGTH, "OSMESA_ROW_LENGTH"}, {OSMESA_Y_UP, "OSMESA_Y_UP"}};
    for (unsigned k = 0; k < sizeof q / sizeof q[0]; k++) {
        GLint v = -12345;
        OSMesaGetIntegerv(q[k].e, &v);
        report(q[k].n, "0x%x", v);
    }
    {
        GLint mw = 0, mh = 0;
        OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &mw);
        OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &mh);
        report("OSMESA_MAX_WIDTH/HEIGHT >= 4096", "%d %d", mw >= 4096, mh >= 4096);
    }
    scene(0.2f, 0.9f, 0.4f);
    finish_and_write(conf_outdir, "rgba_yup1");
    {
        GLint w = 0, h = 0, fmt = 0;
        void *cb = NULL;
        GLboolean ok = OSMesaGetColorBuffer(A, &w, &h, &fmt, &cb);
        report("OSMesaGetColorBuffer ok w h format", "%d %d %d 0x%x", ok, w, h, fmt);
        report("OSMesaGetColorBuffer pointer == buffer", "%d", cb == (void *)bufA);
    }
    {
        /* depth: clear to 1, draw a quad at z=0 (window depth 0.5) covering the left half */
        glClearDepth(1.0);
        glClear(GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glColor3f(1, 1, 1);
        glRectf(-1, -1, 0, 1);
        glDisable(GL_DEPTH_TEST);
        glFinish();
        GLint w = 0, h = 0, bpv = 0;
        void *db = NULL;
        GLboolean ok = OSMesaGetDepthBuffer(A, &w, &h, &bpv, &db);
        report("OSMesaGetDepthBuffer ok w h bytesPerValue", "%d %d %d %d", ok, w, h, bpv);
        if (ok && db && (bpv == 2 || bpv == 4)) {
            GLint dbits = 24;
            glGetIntegerv(GL_DEPTH_BITS, &dbits);
            double maxv = dbits >= 32 ? 4294967295.0 : (double)((1ul << dbits) - 1);
            unsigned long cleared, covered;
            int xr = W - 5, xl = 5, y = H / 2;
            if (bpv == 2) {
                cleared = ((unsigned short *)db)[y * w + xr];
                covered = ((unsigned short *)db)[y * w + xl];
            } else {
                cleared = ((unsigned int *)db)[y * w + xr];
                covered = ((unsigned int *)db)[y * w + xl];
            }
            report("depth raw value at a cleared pixel", "%lu", cleared);
            unsigned long mask = dbits >= 32 ? 0xfffffffful : (1ul << dbits) - 1;
            report("depth at cleared / covered pixel (normalised)", "%.5f %.5f",
                   (cleared & mask) / maxv, (covered & mask) / maxv);
        }
    }

    /* Y_UP 0: memory rows top-down */
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    { GLint v; OSMesaGetIntegerv(OSMESA_Y_UP, &v); report("OSMESA_Y_UP after PixelStore(Y_UP, 0)", "%d", v); }
    memset(bufA, 0, (size_t)W * H * 4);
    scene(0.2f, 0.9f, 0.4f);
    conf_cur.y_up = 0;
    finish_and_write(conf_outdir, "rgba_yup0");
    report("Y_UP 0: first memory pixel = top-left of the image (clear colour)", "%d %d %d",
           bufA[0], bufA[1], bufA[2]);
    {
        const unsigned char *last = bufA + (size_t)(H - 1) * W * 4;
        report("Y_UP 0: last memory row = bottom of the GL window (red bar)", "%d %d %d", last[0], last[1], last[2]);
    }
    OSMesaPixelStore(OSMESA_Y_UP, 1);
    conf_cur.y_up = 1;

    /* ROW_LENGTH: 96-wide rendering into a 128-pixel-stride buffer */
    unsigned char *wide = malloc(128 * H * 4);
    memset(wide, 0x5A, 128 * H * 4);
    conf_make_current_fmt(A, wide, OSMESA_RGBA, W, H);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 128);
    { GLint v; OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v); report("OSMESA_ROW_LENGTH after PixelStore(128)", "%d", v); }
    glViewport(0, 0, W, H);
    scene(0.9f, 0.3f, 0.6f);
    conf_cur.row_length = 128;
    finish_and_write(conf_outdir, "rowlength");
    {
        int untouched = 1;
        for (int y = 0; y < H; y++)
            for (int x = W; x < 128; x++)
                for (int c = 0; c < 4; c++)
                    if (wide[(y * 128 + x) * 4 + c] != 0x5A) untouched = 0;
        report("ROW_LENGTH: bytes right of the view untouched", "%d", untouched);
    }
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 0);

    /* OSMESA_BGRA */
    OSMesaContext B = OSMesaCreateContextExt(OSMESA_BGRA, 24, 0, 0, NULL);
    report("create BGRA context", "%d", B != NULL);
    unsigned char *bufB = calloc((size_t)W * H, 4);
    if (B && conf_make_current_fmt(B, bufB, OSMESA_BGRA, W, H)) {
        GLint v; OSMesaGetIntegerv(OSMESA_FORMAT, &v); report("BGRA ctx OSMESA_FORMAT", "0x%x", v);
        scene(0.2f, 0.9f, 0.4f);
        finish_and_write(conf_outdir, "bgra");
        report("BGRA: first pixel bytes (B G R A)", "%d %d %d %d", bufB[0], bufB[1], bufB[2], bufB[3]);
    }

    /* depth 16 and 32 */
    static const int bits[2] = {16, 32};
    for (int k = 0; k < 2; k++) {
        OSMesaContext D = OSMesaCreateContextExt(OSMESA_RGBA, bits[k], 0, 0, NULL);
        char key[64];
        snprintf(key, sizeof key, "create RGBA depth %d context", bits[k]);
        report(key, "%d", D != NULL);
        if (!D) continue;
        unsigned char *bd = calloc((size_t)W * H, 4);
        conf_make_current_fmt(D, bd, OSMESA_RGBA, W, H);
        GLint db; glGetIntegerv(GL_DEPTH_BITS, &db);
        snprintf(key, sizeof key, "depth %d context GL_DEPTH_BITS", bits[k]);
        report(key, "%d", db);
        depth_scene();
        finish_and_write(conf_outdir, k ? "depth32" : "depth16");
        GLint w, h, bpv; void *dbuf;
        snprintf(key, sizeof key, "depth %d context OSMesaGetDepthBuffer bytesPerValue", bits[k]);
        report(key, "%d", OSMesaGetDepthBuffer(D, &w, &h, &bpv, &dbuf) ? bpv : -1);
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        OSMesaDestroyContext(D);
        free(bd);
    }

    /* two contexts, interleaved */
    OSMesaContext P = conf_create_context(), Q = conf_create_context();
    unsigned char *bp = calloc((size_t)W * H, 4), *bq = calloc((size_t)W * H, 4);
    conf_make_current_fmt(P, bp, OSMESA_RGBA, W, H);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMatrixMode(GL_PROJECTION); glOrtho(-1.5, 1.5, -1, 1, -2, 2); glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0, 0, 0.3f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    conf_make_current_fmt(Q, bq, OSMESA_RGBA, W, H);
    report("context Q: LIGHTING enabled (set only in P)", "%d", glIsEnabled(GL_LIGHTING));
    scene(1, 1, 0);
    conf_make_current_fmt(P, bp, OSMESA_RGBA, W, H);
    report("context P: LIGHTING enabled", "%d", glIsEnabled(GL_LIGHTING));
    conf_sphere(0.9, 20, 14);
    finish_and_write(conf_outdir, "two_ctx_a");
    conf_make_current_fmt(Q, bq, OSMESA_RGBA, W, H);
    glColor3f(0, 1, 1);
    glRectf(0.5f, 0.5f, 0.9f, 0.9f);
    finish_and_write(conf_outdir, "two_ctx_b");

    /* proc address */
    OSMESAproc p = OSMesaGetProcAddress("glLightfv");
    report("OSMesaGetProcAddress(glLightfv) != NULL", "%d", p != NULL);
    if (p) {
        GLfloat red[] = {1, 0, 0, 1}, v[4];
        ((void (*)(GLenum, GLenum, const GLfloat *))p)(GL_LIGHT2, GL_DIFFUSE, red);
        glGetLightfv(GL_LIGHT2, GL_DIFFUSE, v);
        report_f("LIGHT2 DIFFUSE set through the proc address", v, 4);
    }
    report("OSMesaGetProcAddress(OSMesaGetIntegerv) != NULL", "%d", OSMesaGetProcAddress("OSMesaGetIntegerv") != NULL);
    report_errors_drain("errors at end");
    report_close();
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(P);
    OSMesaDestroyContext(Q);
    if (B) OSMesaDestroyContext(B);
    OSMesaDestroyContext(A);
    return 0;
}
