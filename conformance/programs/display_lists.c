/* display_lists.c — display lists holding materials, lights and geometry.
 * 256x128 image, 4x2 tiles of 64x64, glOrtho(-1.2,1.2,-1.2,1.2,-10,10), gluSphere(1,20,14) GLU_SMOOTH inside lists.
 * Lists: L_MAT (GL_COMPILE): material diffuse (0.2,0.5,0.9) specular white shininess 40;
 *        L_LIGHT (GL_COMPILE): LIGHT1 diffuse (1,0.6,0.2), position (-1,1,1,0) — transformed by the modelview current
 *        at glCallList time, not at compile time; glEnable(GL_LIGHT1);
 *        L_SPHERE (GL_COMPILE_AND_EXECUTE, drawn into tile 0 while compiling): the sphere;
 *        L_ALL (GL_COMPILE): glCallList(L_MAT); glCallList(L_LIGHT); glCallList(L_SPHERE) (nested);
 *        L_CM: glColorMaterial(FRONT, DIFFUSE) + glEnable(COLOR_MATERIAL) + glColor3f(0.9,0.9,0.1) + sphere.
 * Tiles: 0 COMPILE_AND_EXECUTE of L_SPHERE (default material, LIGHT0); 1 glCallList(L_ALL); 2 L_ALL under
 * glRotatef(90,0,0,1) (the list's light direction rotates too); 3 glCallLists(2, GL_UNSIGNED_BYTE, {0,1}) with
 * glListBase(L_MAT); 4 L_CM; 5 a list with glMaterial inside glBegin/glEnd per vertex (triangle);
 * 6 L_ALL after glDeleteLists(L_MAT) (the nested call of a deleted list is ignored); 7 glPushAttrib/glPopAttrib
 * inside a list around a material change, then the sphere with the original material.
 * display_lists.txt: glIsList, glGenLists, errors of list misuse, GL_LIST_INDEX/GL_LIST_MODE during compile. */
#include "../common.h"

int main(int argc, char **argv)
{
    conf_begin(argc, argv, 256, 128);
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1.2, 1.2, -1.2, 1.2, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    report_open("display_lists");

    GLuint base = glGenLists(6);
    report("glGenLists(6) != 0", "%d", base != 0);
    GLuint L_MAT = base, L_LIGHT = base + 1, L_SPHERE = base + 2, L_ALL = base + 3, L_CM = base + 4, L_TRI = base + 5;
    GLfloat md[] = {0.2f, 0.5f, 0.9f, 1}, ms[] = {1, 1, 1, 1};
    glNewList(L_MAT, GL_COMPILE);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, md);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, ms);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40);
    glEndList();
    {
        GLfloat v[4];
        glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v);
        report_f("FRONT DIFFUSE after compiling L_MAT (unchanged)", v, 4);
    }
    GLfloat ld[] = {1, 0.6f, 0.2f, 1}, lp[] = {-1, 1, 1, 0};
    glNewList(L_LIGHT, GL_COMPILE);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, ld);
    glLightfv(GL_LIGHT1, GL_POSITION, lp);
    glEnable(GL_LIGHT1);
    glEndList();

    conf_tile(0, 0, 4, 2);
    glNewList(L_SPHERE, GL_COMPILE_AND_EXECUTE);
    {
        GLint idx, mode;
        glGetIntegerv(GL_LIST_INDEX, &idx);
        glGetIntegerv(GL_LIST_MODE, &mode);
        report("LIST_INDEX == L_SPHERE during compile", "%d", (GLuint)idx == L_SPHERE);
        report("LIST_MODE during compile", "0x%04x", mode);
    }
    conf_sphere(1.0, 20, 14);
    glEndList();

    glNewList(L_ALL, GL_COMPILE);
    glCallList(L_MAT);
    glCallList(L_LIGHT);
    glCallList(L_SPHERE);
    glEndList();
    glNewList(L_CM, GL_COMPILE);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.9f, 0.9f, 0.1f);
    glCallList(L_SPHERE);
    glDisable(GL_COLOR_MATERIAL);
    glEndList();
    GLfloat c0[] = {1, 0, 0, 1}, c1[] = {0, 1, 0, 1}, c2[] = {0, 0, 1, 1};
    glNewList(L_TRI, GL_COMPILE);
    glNormal3f(0, 0, 1);
    glBegin(GL_TRIANGLES);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, c0); glVertex2f(-1, -1);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, c1); glVertex2f(1, -1);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, c2); glVertex2f(0, 1);
    glEnd();
    glEndList();

    GLfloat defd[] = {0.8f, 0.8f, 0.8f, 1}, zero[] = {0, 0, 0, 1};
    for (int t = 1; t < 8; t++) {
        conf_tile(t % 4, t / 4, 4, 2);
        glLoadIdentity();
        glDisable(GL_LIGHT1);
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, defd);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, zero);
        switch (t) {
        case 1: glCallList(L_ALL); break;
        case 2: glRotatef(90, 0, 0, 1); glCallList(L_ALL); break;
        case 3: { GLubyte ids[] = {0, 1}; glListBase(L_MAT); glCallLists(2, GL_UNSIGNED_BYTE, ids); glListBase(0);
            glCallList(L_SPHERE); break; }
        case 4: glCallList(L_CM); break;
        case 5: glCallList(L_TRI); break;
        case 6: glDeleteLists(L_MAT, 1); glCallList(L_ALL); break;
        case 7: { GLuint l = glGenLists(1);
            GLfloat red[] = {1, 0, 0, 1};
            glNewList(l, GL_COMPILE);
            glPushAttrib(GL_LIGHTING_BIT);
            glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, red);
            glPopAttrib();
            glEndList();
            glCallList(l);
            glCallList(L_SPHERE);
            glDeleteLists(l, 1);
            break; }
        }
    }
    report("glIsList(L_MAT) after delete", "%d", glIsList(L_MAT));
    report("glIsList(L_ALL)", "%d", glIsList(L_ALL));
    report("glIsList(0)", "%d", glIsList(0));
    report_errors_drain("errors before misuse");
    glEndList();
    report_error("glEndList without glNewList");
    glNewList(0, GL_COMPILE);
    report_error("glNewList(0)");
    glNewList(base + 50, 0x1234);
    report_error("glNewList bad mode");
    glNewList(base + 50, GL_COMPILE);
    glNewList(base + 51, GL_COMPILE);
    report_error("glNewList inside glNewList");
    glEndList();
    report_errors_drain("after closing list");
    glGenLists(-1);
    report_error("glGenLists(-1)");
    glDeleteLists(base, -1);
    report_error("glDeleteLists(n=-1)");
    finish_and_write(conf_outdir, "display_lists");
    return 0;
}
