/* Replays a glimmer GL call trace (crates/cli/src/gl_trace.rs) on Mesa's OSMesa and writes
 * the image as RGBA8 rows, top row first. Usage: replay_osmesa TRACE OUT.rgba */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_ARRAYS 256

static FILE *in;
static float rf(void) { float v; if (fscanf(in, "%f", &v) != 1) exit(20); return v; }
static double rd(void) { double v; if (fscanf(in, "%lf", &v) != 1) exit(21); return v; }
static int ri(void) { int v; if (fscanf(in, "%d", &v) != 1) exit(22); return v; }

int main(int argc, char **argv) {
    if (argc != 3) return 2;
    in = fopen(argv[1], "r");
    if (!in) return 3;
    char op[64];
    if (fscanf(in, "%63s", op) != 1 || strcmp(op, "size") != 0) return 4;
    int w = ri(), h = ri();
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char *buf = malloc((size_t)w * h * 4);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) return 5;
    glDisable(GL_DITHER);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    float *pos[MAX_ARRAYS] = {0}, *nor[MAX_ARRAYS] = {0};
    GLuint *idx = NULL;
    size_t idx_cap = 0;
    while (fscanf(in, "%63s", op) == 1) {
        if (!strcmp(op, "viewport")) { int a = ri(), b = ri(), c = ri(), d = ri(); glViewport(a, b, c, d); }
        else if (!strcmp(op, "clear_color")) { float r = rf(), g = rf(), b = rf(), a = rf(); glClearColor(r, g, b, a); }
        else if (!strcmp(op, "clear")) glClear((GLbitfield)ri());
        else if (!strcmp(op, "enable")) glEnable((GLenum)ri());
        else if (!strcmp(op, "disable")) glDisable((GLenum)ri());
        else if (!strcmp(op, "matrix_mode")) glMatrixMode((GLenum)ri());
        else if (!strcmp(op, "load_identity")) glLoadIdentity();
        else if (!strcmp(op, "perspective")) { double a = rd(), b = rd(), c = rd(), d = rd(); gluPerspective(a, b, c, d); }
        else if (!strcmp(op, "ortho")) { double v[6]; for (int i = 0; i < 6; i++) v[i] = rd(); glOrtho(v[0], v[1], v[2], v[3], v[4], v[5]); }
        else if (!strcmp(op, "look_at")) { float v[9]; for (int i = 0; i < 9; i++) v[i] = rf(); gluLookAt(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]); }
        else if (!strcmp(op, "mult_matrix")) { float m[16]; for (int i = 0; i < 16; i++) m[i] = rf(); glMultMatrixf(m); }
        else if (!strcmp(op, "translate")) { float x = rf(), y = rf(), z = rf(); glTranslatef(x, y, z); }
        else if (!strcmp(op, "rotate")) { float a = rf(), x = rf(), y = rf(), z = rf(); glRotatef(a, x, y, z); }
        else if (!strcmp(op, "scale")) { float x = rf(), y = rf(), z = rf(); glScalef(x, y, z); }
        else if (!strcmp(op, "push_matrix")) glPushMatrix();
        else if (!strcmp(op, "pop_matrix")) glPopMatrix();
        else if (!strcmp(op, "lightfv") || !strcmp(op, "materialfv")) {
            int target = ri(), pname = ri(), n = ri();
            float v[4] = {0};
            for (int i = 0; i < n; i++) v[i] = rf();
            if (op[0] == 'l') glLightfv((GLenum)target, (GLenum)pname, v);
            else glMaterialfv((GLenum)target, (GLenum)pname, v);
        }
        else if (!strcmp(op, "light_modelfv")) { int pname = ri(), n = ri(); float v[4] = {0}; for (int i = 0; i < n; i++) v[i] = rf(); glLightModelfv((GLenum)pname, v); }
        else if (!strcmp(op, "color_material")) { int f = ri(), m = ri(); glColorMaterial((GLenum)f, (GLenum)m); }
        else if (!strcmp(op, "front_face")) glFrontFace((GLenum)ri());
        else if (!strcmp(op, "cull_face")) glCullFace((GLenum)ri());
        else if (!strcmp(op, "shade_model")) glShadeModel((GLenum)ri());
        else if (!strcmp(op, "color")) { float r = rf(), g = rf(), b = rf(), a = rf(); glColor4f(r, g, b, a); }
        else if (!strcmp(op, "arrays")) {
            int id = ri(), n = ri();
            if (id < 0 || id >= MAX_ARRAYS) return 6;
            pos[id] = malloc(sizeof(float) * 3 * (n ? n : 1));
            nor[id] = malloc(sizeof(float) * 3 * (n ? n : 1));
            for (int i = 0; i < n; i++) {
                for (int k = 0; k < 3; k++) pos[id][3 * i + k] = rf();
                for (int k = 0; k < 3; k++) nor[id][3 * i + k] = rf();
            }
        }
        else if (!strcmp(op, "draw")) {
            int id = ri(), mode = ri(), count = ri();
            if (id < 0 || id >= MAX_ARRAYS || !pos[id]) return 7;
            if ((size_t)count > idx_cap) { idx_cap = (size_t)count; idx = realloc(idx, sizeof(GLuint) * idx_cap); }
            for (int i = 0; i < count; i++) idx[i] = (GLuint)ri();
            glVertexPointer(3, GL_FLOAT, 0, pos[id]);
            glNormalPointer(GL_FLOAT, 0, nor[id]);
            glDrawElements((GLenum)mode, count, GL_UNSIGNED_INT, idx);
        }
        else { fprintf(stderr, "unknown trace op %s\n", op); return 8; }
    }
    glFinish();
    GLenum err = glGetError();
    if (err) fprintf(stderr, "GL error 0x%x\n", err);
    FILE *out = fopen(argv[2], "wb");
    if (!out) return 9;
    for (int y = h - 1; y >= 0; y--) fwrite(buf + (size_t)y * w * 4, 1, (size_t)w * 4, out);
    fclose(out);
    OSMesaDestroyContext(ctx);
    return err ? 10 : 0;
}
