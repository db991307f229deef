/* state_defaults.c — initial values (Table 2.10 lighting state, enables, matrices, viewport, misc) through every
 * query flavour: glGetLightfv/iv, glGetMaterialfv/iv, glGetFloatv/Integerv/Booleanv/Doublev, glIsEnabled.
 * Context: OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL) on a 100x60 RGBA buffer; queries happen right after
 * the first OSMesaMakeCurrent, BEFORE glDisable(GL_DITHER), so GL_DITHER's default is visible.
 * Output: state_defaults.txt only (no image). */
#include "../common.h"

#define Q(p) {p, #p}
typedef struct { GLenum e; const char *name; } named;

static void q_all(const char *name, GLenum pname, int n)
{
    GLfloat f[16]; GLint i[16]; GLboolean b[16]; GLdouble d[16];
    char key[128];
    glGetFloatv(pname, f);
    snprintf(key, sizeof key, "%s (f)", name); report_f(key, f, n);
    glGetIntegerv(pname, i);
    snprintf(key, sizeof key, "%s (i)", name); report_i(key, i, n);
    glGetBooleanv(pname, b);
    snprintf(key, sizeof key, "%s (b)", name); report_b(key, b, n);
    glGetDoublev(pname, d);
    snprintf(key, sizeof key, "%s (d)", name); report_d(key, d, n);
}

int main(int argc, char **argv)
{
    conf_init(argc, argv);
    OSMesaContext ctx = conf_create_context();
    unsigned char *buf = calloc(100 * 60, 4);
    if (!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 100, 60)) return 1;
    fprintf(stderr, "GL_RENDERER = %s\n", (const char *)glGetString(GL_RENDERER));
    report_open("state_defaults");

    static const named lpn[] = {Q(GL_AMBIENT), Q(GL_DIFFUSE), Q(GL_SPECULAR), Q(GL_POSITION), Q(GL_SPOT_DIRECTION),
                                Q(GL_SPOT_EXPONENT), Q(GL_SPOT_CUTOFF), Q(GL_CONSTANT_ATTENUATION),
                                Q(GL_LINEAR_ATTENUATION), Q(GL_QUADRATIC_ATTENUATION)};
    static const int lpn_n[] = {4, 4, 4, 4, 3, 1, 1, 1, 1, 1};
    char key[128];
    for (int l = 0; l < 8; l++)
        for (unsigned p = 0; p < sizeof lpn / sizeof lpn[0]; p++) {
            GLfloat f[4]; GLint i[4];
            glGetLightfv(GL_LIGHT0 + l, lpn[p].e, f);
            snprintf(key, sizeof key, "LIGHT%d %s (fv)", l, lpn[p].name); report_f(key, f, lpn_n[p]);
            glGetLightiv(GL_LIGHT0 + l, lpn[p].e, i);
            snprintf(key, sizeof key, "LIGHT%d %s (iv)", l, lpn[p].name); report_i(key, i, lpn_n[p]);
        }
    static const named mpn[] = {Q(GL_AMBIENT), Q(GL_DIFFUSE), Q(GL_SPECULAR), Q(GL_EMISSION), Q(GL_SHININESS),
                                Q(GL_COLOR_INDEXES)};
    static const int mpn_n[] = {4, 4, 4, 4, 1, 3};
    for (int face = 0; face < 2; face++)
        for (unsigned p = 0; p < sizeof mpn / sizeof mpn[0]; p++) {
            GLfloat f[4]; GLint i[4];
            GLenum fe = face ? GL_BACK : GL_FRONT;
            glGetMaterialfv(fe, mpn[p].e, f);
            snprintf(key, sizeof key, "%s %s (fv)", face ? "BACK" : "FRONT", mpn[p].name); report_f(key, f, mpn_n[p]);
            glGetMaterialiv(fe, mpn[p].e, i);
            snprintf(key, sizeof key, "%s %s (iv)", face ? "BACK" : "FRONT", mpn[p].name); report_i(key, i, mpn_n[p]);
        }
    struct { GLenum e; const char *name; int n; } gets[] = {
        {GL_LIGHT_MODEL_AMBIENT, "LIGHT_MODEL_AMBIENT", 4},
        {GL_LIGHT_MODEL_LOCAL_VIEWER, "LIGHT_MODEL_LOCAL_VIEWER", 1},
        {GL_LIGHT_MODEL_TWO_SIDE, "LIGHT_MODEL_TWO_SIDE", 1},
        {GL_LIGHT_MODEL_COLOR_CONTROL, "LIGHT_MODEL_COLOR_CONTROL", 1},
        {GL_COLOR_MATERIAL_FACE, "COLOR_MATERIAL_FACE", 1},
        {GL_COLOR_MATERIAL_PARAMETER, "COLOR_MATERIAL_PARAMETER", 1},
        {GL_SHADE_MODEL, "SHADE_MODEL", 1},
        {GL_FRONT_FACE, "FRONT_FACE", 1},
        {GL_CULL_FACE_MODE, "CULL_FACE_MODE", 1},
        {GL_MATRIX_MODE, "MATRIX_MODE", 1},
        {GL_MODELVIEW_MATRIX, "MODELVIEW_MATRIX", 16},
        {GL_PROJECTION_MATRIX, "PROJECTION_MATRIX", 16},
        {GL_TEXTURE_MATRIX, "TEXTURE_MATRIX", 16},
        {GL_MODELVIEW_STACK_DEPTH, "MODELVIEW_STACK_DEPTH", 1},
        {GL_PROJECTION_STACK_DEPTH, "PROJECTION_STACK_DEPTH", 1},
        {GL_TEXTURE_STACK_DEPTH, "TEXTURE_STACK_DEPTH", 1},
        {GL_ATTRIB_STACK_DEPTH, "ATTRIB_STACK_DEPTH", 1},
        {GL_VIEWPORT, "VIEWPORT", 4},
        {GL_DEPTH_RANGE, "DEPTH_RANGE", 2},
        {GL_SCISSOR_BOX, "SCISSOR_BOX", 4},
        {GL_CURRENT_COLOR, "CURRENT_COLOR", 4},
        {GL_CURRENT_NORMAL, "CURRENT_NORMAL", 3},
        {GL_CURRENT_RASTER_POSITION, "CURRENT_RASTER_POSITION", 4},
        {GL_CURRENT_RASTER_COLOR, "CURRENT_RASTER_COLOR", 4},
        {GL_DEPTH_FUNC, "DEPTH_FUNC", 1},
        {GL_DEPTH_WRITEMASK, "DEPTH_WRITEMASK", 1},
        {GL_DEPTH_CLEAR_VALUE, "DEPTH_CLEAR_VALUE", 1},
        {GL_COLOR_CLEAR_VALUE, "COLOR_CLEAR_VALUE", 4},
        {GL_COLOR_WRITEMASK, "COLOR_WRITEMASK", 4},
        {GL_BLEND_SRC, "BLEND_SRC", 1},
        {GL_BLEND_DST, "BLEND_DST", 1},
        {GL_POLYGON_MODE, "POLYGON_MODE", 2},
        {GL_POINT_SIZE, "POINT_SIZE", 1},
        {GL_LINE_WIDTH, "LINE_WIDTH", 1},
        {GL_MAX_LIGHTS, "MAX_LIGHTS", 1},
        {GL_MAX_MODELVIEW_STACK_DEPTH, "MAX_MODELVIEW_STACK_DEPTH", 1},
        {GL_MAX_PROJECTION_STACK_DEPTH, "MAX_PROJECTION_STACK_DEPTH", 1},
        {GL_MAX_TEXTURE_STACK_DEPTH, "MAX_TEXTURE_STACK_DEPTH", 1},
        {GL_MAX_ATTRIB_STACK_DEPTH, "MAX_ATTRIB_STACK_DEPTH", 1},
        {GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, "MAX_CLIENT_ATTRIB_STACK_DEPTH", 1},
        {GL_MAX_LIST_NESTING, "MAX_LIST_NESTING", 1},
        {GL_MAX_CLIP_PLANES, "MAX_CLIP_PLANES", 1},
        {GL_RED_BITS, "RED_BITS", 1}, {GL_GREEN_BITS, "GREEN_BITS", 1}, {GL_BLUE_BITS, "BLUE_BITS", 1},
        {GL_ALPHA_BITS, "ALPHA_BITS", 1}, {GL_DEPTH_BITS, "DEPTH_BITS", 1}, {GL_STENCIL_BITS, "STENCIL_BITS", 1},
        {GL_RGBA_MODE, "RGBA_MODE", 1}, {GL_DOUBLEBUFFER, "DOUBLEBUFFER", 1},
        {GL_LIST_BASE, "LIST_BASE", 1}, {GL_LIST_INDEX, "LIST_INDEX", 1},
        {GL_PACK_ALIGNMENT, "PACK_ALIGNMENT", 1}, {GL_UNPACK_ALIGNMENT, "UNPACK_ALIGNMENT", 1},
        {GL_PACK_ROW_LENGTH, "PACK_ROW_LENGTH", 1},
    };
    for (unsigned k = 0; k < sizeof gets / sizeof gets[0]; k++) q_all(gets[k].name, gets[k].e, gets[k].n);

    static const named en[] = {
        Q(GL_LIGHTING), Q(GL_LIGHT0), Q(GL_LIGHT1), Q(GL_LIGHT2), Q(GL_LIGHT3), Q(GL_LIGHT4), Q(GL_LIGHT5),
        Q(GL_LIGHT6), Q(GL_LIGHT7), Q(GL_COLOR_MATERIAL), Q(GL_NORMALIZE), Q(GL_RESCALE_NORMAL), Q(GL_CULL_FACE),
        Q(GL_DEPTH_TEST), Q(GL_BLEND), Q(GL_DITHER), Q(GL_ALPHA_TEST), Q(GL_SCISSOR_TEST), Q(GL_STENCIL_TEST),
        Q(GL_FOG), Q(GL_TEXTURE_2D), Q(GL_TEXTURE_1D), Q(GL_POINT_SMOOTH), Q(GL_LINE_SMOOTH), Q(GL_POLYGON_SMOOTH),
        Q(GL_LINE_STIPPLE), Q(GL_POLYGON_STIPPLE), Q(GL_POLYGON_OFFSET_FILL), Q(GL_AUTO_NORMAL),
        Q(GL_COLOR_LOGIC_OP), Q(GL_CLIP_PLANE0), Q(GL_VERTEX_ARRAY), Q(GL_NORMAL_ARRAY), Q(GL_COLOR_ARRAY),
        Q(GL_MULTISAMPLE)};
    for (unsigned k = 0; k < sizeof en / sizeof en[0]; k++) {
        GLboolean b;
        glGetBooleanv(en[k].e, &b);
        snprintf(key, sizeof key, "glIsEnabled(%s) glGetBooleanv", en[k].name);
        report(key, "%s %s", glIsEnabled(en[k].e) ? "TRUE" : "FALSE", b ? "TRUE" : "FALSE");
    }
    report_errors_drain("errors after all queries");
    report_close();
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
