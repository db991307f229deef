/* light_params.c — glLight colour and position parameters.
 * 256x256 image, 4x4 tiles of 64x64 (tile 0 = top-left, row-major). Each tile: glOrtho(-1.2,1.2,-1.2,1.2,-10,10),
 * identity modelview, lit gluSphere(1, 24, 16) GLU_SMOOTH; material default except specular (1,1,1,1), shininess 20.
 * Tiles: 0 defaults; 1 light ambient only; 2 diffuse only; 3 specular only; 4 pos (1,1,1,0); 5 pos (-1,0.5,0.3,0);
 * 6 pos (0.5,0.5,2,1)+linear att 0.3; 7 pos (1,1,4,2) (= tile 6 after /w) + linear att 0.3;
 * 8 positional light set under a rotated modelview (frozen at call time); 9 LIGHT1 alone (default diffuse 0);
 * 10 LIGHT0+LIGHT1; 11 all 8 lights; 12 negative diffuse; 13 diffuse > 1; 14 w=0 under scaled modelview;
 * 15 pos (0,0,-3,-1) (w<0). Also writes light_params.txt with glGetLightfv of what was set. */
#include "../common.h"

static const GLfloat white[] = {1, 1, 1, 1}, black[] = {0, 0, 0, 1};

static void reset_lights(void)
{
    for (int i = 0; i < 8; i++) {
        GLenum l = GL_LIGHT0 + i;
        glDisable(l);
        const GLfloat *d = i == 0 ? white : black;
        GLfloat pos[] = {0, 0, 1, 0}, sd[] = {0, 0, -1};
        glLightfv(l, GL_AMBIENT, black);
        glLightfv(l, GL_DIFFUSE, d);
        glLightfv(l, GL_SPECULAR, d);
        glLightfv(l, GL_POSITION, pos);
        glLightfv(l, GL_SPOT_DIRECTION, sd);
        glLightf(l, GL_SPOT_EXPONENT, 0);
        glLightf(l, GL_SPOT_CUTOFF, 180);
        glLightf(l, GL_CONSTANT_ATTENUATION, 1);
        glLightf(l, GL_LINEAR_ATTENUATION, 0);
        glLightf(l, GL_QUADRATIC_ATTENUATION, 0);
    }
}

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 256, 256);
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    GLfloat spec[] = {1, 1, 1, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);
    report_open("light_params");

    for (int t = 0; t < 16; t++) {
        conf_tile(t % 4, t / 4, 4, 4);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(-1.2, 1.2, -1.2, 1.2, -10, 10);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        reset_lights();
        glEnable(GL_LIGHT0);
        switch (t) {
        case 0: break;
        case 1: { GLfloat a[] = {0.5f, 0.2f, 0.1f, 1};
            glLightfv(GL_LIGHT0, GL_AMBIENT, a); glLightfv(GL_LIGHT0, GL_DIFFUSE, black);
            glLightfv(GL_LIGHT0, GL_SPECULAR, black); break; }
        case 2: { GLfloat d[] = {0.2f, 0.9f, 0.4f, 1};
            glLightfv(GL_LIGHT0, GL_DIFFUSE, d); glLightfv(GL_LIGHT0, GL_SPECULAR, black); break; }
        case 3: { GLfloat s[] = {0.3f, 0.6f, 1.0f, 1};
            glLightfv(GL_LIGHT0, GL_DIFFUSE, black); glLightfv(GL_LIGHT0, GL_SPECULAR, s); break; }
        case 4: { GLfloat p[] = {1, 1, 1, 0}; glLightfv(GL_LIGHT0, GL_POSITION, p); break; }
        case 5: { GLfloat p[] = {-1, 0.5f, 0.3f, 0}; glLightfv(GL_LIGHT0, GL_POSITION, p); break; }
        case 6: { GLfloat p[] = {0.5f, 0.5f, 2, 1}; glLightfv(GL_LIGHT0, GL_POSITION, p);
            glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.3f); break; }
        case 7: { GLfloat p[] = {1, 1, 4, 2}; glLightfv(GL_LIGHT0, GL_POSITION, p);
            glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.3f); break; }
        case 8: { GLfloat p[] = {0, 0, 3, 1};
            glPushMatrix(); glRotatef(60, 0, 1, 0); glLightfv(GL_LIGHT0, GL_POSITION, p); glPopMatrix(); break; }
        case 9: glDisable(GL_LIGHT0); glEnable(GL_LIGHT1); break;
        case 10: { GLfloat d1[] = {0.9f, 0.3f, 0.1f, 1}, p1[] = {-1, -1, 0.5f, 0};
            glEnable(GL_LIGHT1); glLightfv(GL_LIGHT1, GL_DIFFUSE, d1); glLightfv(GL_LIGHT1, GL_POSITION, p1);
            GLfloat d0[] = {0.1f, 0.3f, 0.8f, 1}; glLightfv(GL_LIGHT0, GL_DIFFUSE, d0); break; }
        case 11:
            for (int i = 0; i < 8; i++) {
                GLfloat d[] = {0.15f + 0.1f * (i & 1), 0.1f + 0.05f * (i % 3), 0.12f + 0.03f * i, 1};
                GLfloat p[] = {(float)(i % 3) - 1, (float)(i / 3) - 1, 1, (i & 1) ? 1.0f : 0.0f};
                glEnable(GL_LIGHT0 + i);
                glLightfv(GL_LIGHT0 + i, GL_DIFFUSE, d);
                glLightfv(GL_LIGHT0 + i, GL_SPECULAR, d);
                glLightfv(GL_LIGHT0 + i, GL_POSITION, p);
            }
            break;
        case 12: { GLfloat n[] = {-0.5f, 0.2f, -0.3f, 1}, p1[] = {1, 0, 1, 0};
            glEnable(GL_LIGHT1); glLightfv(GL_LIGHT1, GL_DIFFUSE, n); glLightfv(GL_LIGHT1, GL_POSITION, p1); break; }
        case 13: { GLfloat d[] = {2.0f, 1.5f, 0.5f, 1}; glLightfv(GL_LIGHT0, GL_DIFFUSE, d); break; }
        case 14: { GLfloat p[] = {0.3f, 0.6f, 1, 0};
            glPushMatrix(); glScalef(3, 0.5f, 2); glLightfv(GL_LIGHT0, GL_POSITION, p); glPopMatrix(); break; }
        case 15: { GLfloat p[] = {0, 0, -3, -1}; glLightfv(GL_LIGHT0, GL_POSITION, p);
            glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.1f); break; }
        }
        char key[64];
        GLfloat v[4];
        snprintf(key, sizeof key, "tile%d LIGHT0 POSITION", t);
        glGetLightfv(GL_LIGHT0, GL_POSITION, v);
        report_f(key, v, 4);
        snprintf(key, sizeof key, "tile%d LIGHT0 DIFFUSE", t);
        glGetLightfv(GL_LIGHT0, GL_DIFFUSE, v);
        report_f(key, v, 4);
        conf_sphere(1.0, 24, 16);
    }
    report_errors_drain("errors at end");
    finish_and_write(conf_outdir, "light_params");
    return 0;
}
