/* depth_values.c — the depth buffer's values, not only what the depth test lets through:
 * glReadPixels(GL_DEPTH_COMPONENT, GL_UNSIGNED_INT) after drawing random triangles and points,
 * under glOrtho and glFrustum, the default depth range and glDepthRange(0.1, 0.7), a full and an
 * offset viewport. Each case reports how many pixels were written and a hash of their 24-bit
 * depths (an FNV-1a hash, written with an `h` so the comparison is exact, not 1e-6 relative).
 * Pins the window transform (llvmpipe fuses (x·oow)·scale + translate into one multiply-add, and
 * keeps the depth range in float) and the depth planes of triangles: a one-ulp difference of a
 * window coordinate changes ~1 in 5 interpolated depths by one unit.
 * depth_values.txt only; a 96x96 RGBA context with 24 depth bits is current. */
#include "../common.h"

#define S 96

static unsigned rng = 2463534242u;
static float uniform(float lo, float hi) { return conf_uniform(&rng, lo, hi); }

int main(int argc, char **argv)
{
    conf_begin(argc, argv, S, S);
    report_open("depth_values");
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    const char *proj_name[2] = {"ortho", "frustum"};
    for (int proj = 0; proj < 2; proj++)
        for (int range = 0; range < 2; range++)
            for (int vp = 0; vp < 2; vp++) {
                glMatrixMode(GL_PROJECTION);
                glLoadIdentity();
                if (proj == 0) glOrtho(-2, 2, -2, 2, -1, 9);
                else glFrustum(-0.6, 0.7, -0.65, 0.55, 1.2, 9.5);
                glMatrixMode(GL_MODELVIEW);
                glLoadIdentity();
                glTranslatef(0.1f, -0.2f, -4.5f);
                glRotatef(37, 0.3f, 1, 0.2f);
                glDepthRange(range ? 0.1 : 0.0, range ? 0.7 : 1.0);
                if (vp) glViewport(7, 3, 81, 85);
                else glViewport(0, 0, S, S);
                char key[64];
                /* triangles, one by one so that each covers what it can */
                for (int t = 0; t < 4; t++) {
                    glClear(GL_DEPTH_BUFFER_BIT);
                    glBegin(GL_TRIANGLES);
                    for (int k = 0; k < 3; k++) {
                        float x = uniform(-1.3f, 1.3f), y = uniform(-1.3f, 1.3f), z = uniform(-1.3f, 1.3f);
                        glVertex3f(x, y, z);
                    }
                    glEnd();
                    snprintf(key, sizeof key, "%s range %d viewport %d triangle %d", proj_name[proj], range, vp, t);
                    conf_report_depths(key, S, S);
                }
                /* points: each a vertex's window depth */
                glClear(GL_DEPTH_BUFFER_BIT);
                glBegin(GL_POINTS);
                for (int k = 0; k < 64; k++) {
                    float x = uniform(-1.3f, 1.3f), y = uniform(-1.3f, 1.3f), z = uniform(-1.3f, 1.3f);
                    glVertex3f(x, y, z);
                }
                glEnd();
                snprintf(key, sizeof key, "%s range %d viewport %d points", proj_name[proj], range, vp);
                conf_report_depths(key, S, S);
            }
    report_errors_drain("errors at end");
    report_close();
    return 0;
}
