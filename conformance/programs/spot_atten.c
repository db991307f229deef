/* spot_atten.c — spot lights and distance attenuation on a tessellated floor.
 * 256x192 image, 4x3 tiles of 64x64. Each tile: glOrtho(-1,1,-1,1,-10,10), identity modelview, floor = 24x24
 * GL_QUADS grid over [-1,1]^2 at z=0, normal (0,0,1). Material: ambient 0, diffuse (0.9,0.9,0.9,1), specular 0.
 * LIGHT_MODEL_AMBIENT (0.05,0.05,0.05,1). LIGHT0 white diffuse, positional at (0,0,1.2,1) pointing (0,0,-1) unless noted.
 * Tiles: 0 exp 0 cutoff 30; 1 exp 10 cutoff 30; 2 exp 128 cutoff 30; 3 exp 0 cutoff 90 direction (1,0,-0.3);
 * 4 exp 0 cutoff 180; 5 exp 10 cutoff 45 direction (0,0,-5) (non-unit); 6 direction (0.3,0.2,-1) set under a
 * glRotatef(40,0,0,1) modelview (direction transformed by the upper 3x3), cutoff 40 exp 5;
 * 7 directional spot: position (0,0,1,0), direction (0.45,0,-1), cutoff 30, exp 20 (constant factor);
 * 8 constant att 2.0; 9 linear att 1.5; 10 quadratic att 2.0 with light ambient (0.3,0.1,0.1) (attenuated too);
 * 11 edge case: light at (0,0,0.6,1) pointing AWAY (0,0,1), cutoff 90, exp 0 (x clamps to 0 >= cos 90).
 * Also spot_atten.txt: glGetLightfv SPOT_DIRECTION / POSITION / EXPONENT / CUTOFF / attenuation per tile. */
#include "../common.h"

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 256, 192);
    glClearColor(0, 0, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    GLfloat lma[] = {0.05f, 0.05f, 0.05f, 1}, zero[] = {0, 0, 0, 1}, dif[] = {0.9f, 0.9f, 0.9f, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lma);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, zero);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, dif);
    report_open("spot_atten");
    for (int t = 0; t < 12; t++) {
        conf_tile(t % 4, t / 4, 4, 3);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(-1, 1, -1, 1, -10, 10);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        GLfloat pos[] = {0, 0, 1.2f, 1}, dir[] = {0, 0, -1};
        GLfloat exp_ = 0, cut = 180, k0 = 1, k1 = 0, k2 = 0;
        GLfloat amb[] = {0, 0, 0, 1};
        switch (t) {
        case 0: cut = 30; break;
        case 1: cut = 30; exp_ = 10; break;
        case 2: cut = 30; exp_ = 128; break;
        case 3: cut = 90; dir[0] = 1; dir[2] = -0.3f; break;
        case 4: cut = 180; break;
        case 5: cut = 45; exp_ = 10; dir[2] = -5; break;
        case 6: cut = 40; exp_ = 5; dir[0] = 0.3f; dir[1] = 0.2f; break;
        case 7: pos[2] = 1; pos[3] = 0; dir[0] = 0.45f; cut = 30; exp_ = 20; break;
        case 8: k0 = 2; break;
        case 9: k1 = 1.5f; break;
        case 10: k2 = 2; amb[0] = 0.3f; amb[1] = 0.1f; amb[2] = 0.1f; break;
        case 11: pos[2] = 0.6f; dir[2] = 1; cut = 90; break;
        }
        glLightfv(GL_LIGHT0, GL_POSITION, pos);
        if (t == 6) {
            glPushMatrix();
            glRotatef(40, 0, 0, 1);
            glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
            glPopMatrix();
        } else {
            glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
        }
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, exp_);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cut);
        glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, k0);
        glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, k1);
        glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, k2);
        glLightfv(GL_LIGHT0, GL_AMBIENT, amb);

        char key[80];
        GLfloat v[4];
        GLint iv[4];
        snprintf(key, sizeof key, "tile%d SPOT_DIRECTION", t);
        glGetLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, v); report_f(key, v, 3);
        snprintf(key, sizeof key, "tile%d POSITION", t);
        glGetLightfv(GL_LIGHT0, GL_POSITION, v); report_f(key, v, 4);
        snprintf(key, sizeof key, "tile%d SPOT_EXPONENT/CUTOFF", t);
        glGetLightfv(GL_LIGHT0, GL_SPOT_EXPONENT, v); glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF, v + 1);
        report_f(key, v, 2);
        snprintf(key, sizeof key, "tile%d ATTENUATION k0 k1 k2", t);
        glGetLightfv(GL_LIGHT0, GL_CONSTANT_ATTENUATION, v);
        glGetLightfv(GL_LIGHT0, GL_LINEAR_ATTENUATION, v + 1);
        glGetLightfv(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, v + 2);
        report_f(key, v, 3);
        snprintf(key, sizeof key, "tile%d SPOT_CUTOFF as int", t);
        glGetLightiv(GL_LIGHT0, GL_SPOT_CUTOFF, iv); report_i(key, iv, 1);

        glColor3f(1, 1, 1);
        conf_grid_quads(-1, -1, 1, 1, 0, 24);
    }
    report_errors_drain("errors at end");
    finish_and_write(conf_outdir, "spot_atten");
    return 0;
}
